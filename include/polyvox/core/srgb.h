// srgb.h — the colour space of painted colours (docs/export.md, Colour).
//
// A painted colour is sRGB-encoded (IEC 61966-2-1): the numbers the colour picker shows, the
// bytes a voxel stores, and what the screen shows for a surface facing the key light. The renderer
// decodes them to linear light to shade and encodes the result for display; formats whose colours
// are linear by definition (glTF's COLOR_0 and baseColorFactor) get them decoded; formats that
// store display colours (PLY, OBJ, MagicaVoxel .vox) get the sRGB values, rounded to bytes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pv {

// One sRGB-encoded channel (0..1) to linear light (0..1); outside 0..1 is clamped.
inline float srgb_to_linear(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// One linear channel (0..1) to sRGB encoding (0..1); outside 0..1 is clamped.
inline float linear_to_srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// A channel 0..1 to the nearest byte (0.9 -> 230, not 229); outside 0..1 is clamped.
inline uint8_t unit_to_byte(float c) {
    return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

}  // namespace pv
