// image_decoder.cpp — see image_decoder.h. stb_image's implementation lives only in this file, its
// functions static (STB_IMAGE_STATIC), so no other copy of it (Assimp has one) is interposed, and
// only the PNG and JPEG readers are compiled: each reader is attack surface.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_MAX_DIMENSIONS 16384
#include <stb/stb_image.h>

#include "image_decoder.h"

#include <climits>
#include <cstring>
#include <memory>

namespace pv::interchange::detail {
namespace {

bool fits_int(std::string_view bytes, std::string& reason) {
    if (bytes.size() <= size_t(INT_MAX)) return true;
    reason = "the image is larger than 2 GiB";
    return false;
}

std::string failure() {
    const char* why = stbi_failure_reason();
    return why && *why ? std::string("stb_image: ") + why : "stb_image cannot read it";
}

}  // namespace

bool image_header(std::string_view bytes, uint32_t& width, uint32_t& height, std::string& reason) {
    if (!fits_int(bytes, reason)) return false;
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h,
                               &channels) ||
        w <= 0 || h <= 0) {
        reason = "it is not a PNG or JPEG image (" + failure() + ")";
        return false;
    }
    if (w > STBI_MAX_DIMENSIONS || h > STBI_MAX_DIMENSIONS) {
        reason = "it is " + std::to_string(w) + " x " + std::to_string(h) +
                 " pixels; a side may be at most " + std::to_string(STBI_MAX_DIMENSIONS);
        return false;
    }
    width = uint32_t(w);
    height = uint32_t(h);
    return true;
}

bool decode_image_rgba8(std::string_view bytes, uint32_t& width, uint32_t& height, std::vector<uint8_t>& rgba,
                        std::string& reason) {
    if (!fits_int(bytes, reason)) return false;
    int w = 0, h = 0, channels = 0;
    const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h,
                              &channels, 4),
        stbi_image_free);
    if (!pixels || w <= 0 || h <= 0) {
        reason = "decoding it failed (" + failure() + ")";
        return false;
    }
    width = uint32_t(w);
    height = uint32_t(h);
    rgba.resize(size_t(width) * height * 4);
    std::memcpy(rgba.data(), pixels.get(), rgba.size());
    return true;
}

}  // namespace pv::interchange::detail
