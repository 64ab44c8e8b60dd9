// scene_rules.h — what a painting may hold, in one place: the Engine checks every command with
// these rules and the scene file's reader and writer check every file with them, so a state the
// Engine accepts can always be saved (a name the writer would refuse used to lose the whole save)
// and a file that opens holds nothing the Engine would refuse.
//
// Each check returns an empty string when the value is acceptable, else why not (for a message
// that names the value's place: "new layer: the name ...", "layer 3 (\"Arm\"): ...").
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/core/finite.h"
#include "polyvox/gpu/node_layout.h"

namespace pv::interchange::rules {

inline constexpr size_t kMaxNameBytes = 4096;
inline constexpr size_t kMaxToolBytes = 64;
// Voxels from 1 um to 100 m, and a layer's cube (voxel size x 2^depth) and position within
// 100 km of the origin: far beyond any room-scale painting, small enough that every coordinate
// and bound stays finite in float (3e38 m voxels made exports with infinite bounds).
inline constexpr float kMinVoxelSize = 1e-6f;
inline constexpr float kMaxVoxelSize = 100.0f;
inline constexpr double kMaxLayerExtent = 1e5;
inline constexpr float kMaxCoordinate = 1e5f;
// A brush tip from 1 um to 1 km on each axis.
inline constexpr float kMinBrushExtent = 1e-6f;
inline constexpr float kMaxBrushExtent = 1000.0f;

// Printable UTF-8 text: well-formed (no overlong forms, surrogates or code points past U+10FFFF),
// with no control characters (C0 including NUL and ESC, DEL, C1), so a name reaches the terminal
// and a glTF file's JSON as what the artist typed and nothing else.
inline std::string check_text(std::string_view s, size_t max_bytes) {
    if (s.size() > max_bytes)
        return "is " + std::to_string(s.size()) + " bytes, more than " + std::to_string(max_bytes);
    for (size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        uint32_t cp = 0;
        size_t n = 0;
        if (b < 0x80) {
            cp = b;
            n = 1;
        } else if ((b & 0xE0) == 0xC0) {
            cp = b & 0x1Fu;
            n = 2;
        } else if ((b & 0xF0) == 0xE0) {
            cp = b & 0x0Fu;
            n = 3;
        } else if ((b & 0xF8) == 0xF0) {
            cp = b & 0x07u;
            n = 4;
        } else {
            return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
        }
        if (i + n > s.size()) return "is not valid UTF-8 (it ends inside a character)";
        for (size_t k = 1; k < n; ++k) {
            const auto c = static_cast<unsigned char>(s[i + k]);
            if ((c & 0xC0) != 0x80) return "is not valid UTF-8 (byte " + std::to_string(i + k) + ")";
            cp = cp << 6 | (c & 0x3Fu);
        }
        const uint32_t smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < smallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
        if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0))
            return "holds a control character (code " + std::to_string(cp) + " at byte " + std::to_string(i) +
                   ")";
        i += n;
    }
    return {};
}

inline std::string check_layer_name(std::string_view name) {
    const std::string why = check_text(name, kMaxNameBytes);
    return why.empty() ? why : "the name " + why;
}

// Tool names are file names in kernels/tools: letters, digits, _ and -, nothing that walks paths.
inline std::string check_tool_name(std::string_view tool) {
    bool ok = !tool.empty() && tool.size() <= kMaxToolBytes;
    for (char c : tool)
        ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-');
    if (ok) return {};
    return "the tool \"" + std::string(tool.substr(0, 80)) + "\" is not a tool name (1 to " +
           std::to_string(kMaxToolBytes) + " letters, digits, _ and -)";
}

inline std::string check_brush_extent(glm::vec3 extent) {
    for (int a = 0; a < 3; ++a)
        if (!(extent[a] >= kMinBrushExtent && extent[a] <= kMaxBrushExtent))
            return "the tip's size must be between 1 um and 1 km on every axis";
    return {};
}

inline std::string check_placement(glm::vec3 position, glm::quat orientation, float voxel_size,
                                   uint32_t depth) {
    if (!finite(position) || !finite(orientation)) return "the position or orientation is not finite";
    for (int a = 0; a < 3; ++a)
        if (std::abs(position[a]) > kMaxCoordinate) return "the position is more than 100 km from the origin";
    if (glm::dot(orientation, orientation) < 1e-12f) return "the orientation is a zero quaternion";
    if (!(voxel_size >= kMinVoxelSize && voxel_size <= kMaxVoxelSize))
        return "the voxel size must be between 1 um and 100 m";
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        return "the depth " + std::to_string(depth) + " is outside " + std::to_string(PV_MIN_DEPTH) + ".." +
               std::to_string(PV_MAX_DEPTH);
    if (double(voxel_size) * std::ldexp(1.0, int(depth)) > kMaxLayerExtent)
        return "the layer's cube (voxel size x 2^depth) is more than 100 km wide";
    return {};
}

}  // namespace pv::interchange::rules
