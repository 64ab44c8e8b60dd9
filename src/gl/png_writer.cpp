#include "polyvox/gl/png_writer.h"

#include <png.h>

#include <stdexcept>

namespace pv::gl {

// libpng's simplified API reports errors in png_image::message instead of longjmp, which would
// skip C++ destructors.

void write_png_rgba8(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba, bool flip_y) {
    if (w <= 0 || h <= 0 || rgba.size() != static_cast<size_t>(w) * static_cast<size_t>(h) * 4) {
        throw std::runtime_error("write_png_rgba8(" + path + "): " + std::to_string(rgba.size()) +
                                 " bytes is not " + std::to_string(w) + "x" + std::to_string(h) + " RGBA");
    }
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(w);
    image.height = static_cast<png_uint_32>(h);
    image.format = PNG_FORMAT_RGBA;
    // A negative stride makes libpng walk the rows bottom-up.
    const png_int_32 stride = (flip_y ? -1 : 1) * static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(image));
    if (png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), stride, nullptr) == 0) {
        const std::string message = image.message;
        png_image_free(&image);
        throw std::runtime_error("write_png_rgba8(" + path + "): " + message);
    }
}

PngImage read_png_rgba8(const std::string& path) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
        throw std::runtime_error("read_png_rgba8(" + path + "): " + std::string(image.message));
    }
    image.format = PNG_FORMAT_RGBA;
    PngImage out;
    out.width = static_cast<int>(image.width);
    out.height = static_cast<int>(image.height);
    out.rgba.resize(PNG_IMAGE_SIZE(image));
    if (png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) == 0) {
        const std::string message = image.message;
        png_image_free(&image);
        throw std::runtime_error("read_png_rgba8(" + path + "): " + message);
    }
    return out;
}

}  // namespace pv::gl
