#include "polyvox/gl/png_writer.h"

#include <png.h>

#include <stdexcept>

#include "polyvox/core/files.h"

namespace pv::gl {

// libpng's simplified API reports errors in png_image::message instead of longjmp, which would
// skip C++ destructors. The image is encoded in memory and then written atomically, so a full
// disk or a kill never leaves half a PNG over an old one.

void write_png_rgba8(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba, bool flip_y) {
    if (w <= 0 || h <= 0 || rgba.size() != static_cast<size_t>(w) * static_cast<size_t>(h) * 4) {
        throw std::runtime_error("write_png_rgba8(" + path + "): " + std::to_string(rgba.size()) +
                                 " bytes is not " + std::to_string(w) + "x" + std::to_string(h) + " RGBA");
    }
    const auto encode = [&](std::vector<uint8_t>& out) {
        png_image image{};
        image.version = PNG_IMAGE_VERSION;
        image.width = static_cast<png_uint_32>(w);
        image.height = static_cast<png_uint_32>(h);
        image.format = PNG_FORMAT_RGBA;
        // A negative stride makes libpng walk the rows bottom-up.
        const png_int_32 stride = (flip_y ? -1 : 1) * static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(image));
        png_alloc_size_t size = out.size();
        const bool ok =
            png_image_write_to_memory(&image, out.data(), &size, 0, rgba.data(), stride, nullptr) != 0;
        const std::string message = image.message;
        png_image_free(&image);
        if (ok) {
            out.resize(size);
            return true;
        }
        if (size > out.size()) {  // too small: libpng says how much it needs
            out.resize(size);
            return false;
        }
        throw std::runtime_error(path + ": encoding the PNG failed: " + message);
    };
    // Rendered images compress well; one retry at the size libpng asks for covers the rest.
    std::vector<uint8_t> png(rgba.size() / 4 + 4096);
    if (!encode(png) && !encode(png)) throw std::runtime_error(path + ": encoding the PNG failed");
    write_file_atomically(path, {reinterpret_cast<const char*>(png.data()), png.size()});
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
