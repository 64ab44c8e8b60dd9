// image_decoder.h — PNG and JPEG files decoded to RGBA8 by stb_image (Debian's libstb-dev), which
// is compiled in image_decoder.cpp for those two formats alone and without the project's warnings.
// The size is read from the header first, so the caller can refuse an image before it is decoded.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pv::interchange::detail {

// The width and height the image's header gives; false (and `reason`) when it is no PNG or JPEG
// stb_image reads, or when a side is beyond 16 384.
bool image_header(std::string_view bytes, uint32_t& width, uint32_t& height, std::string& reason);

// The image as rows of RGBA8 from the top; false (and `reason`) when it cannot be decoded.
bool decode_image_rgba8(std::string_view bytes, uint32_t& width, uint32_t& height, std::vector<uint8_t>& rgba,
                        std::string& reason);

}  // namespace pv::interchange::detail
