// mesh_import_texture.h — base-colour textures sampled into an import's voxel colours: a decoded
// image with its wrap modes, and the colour at a point of a textured triangle. The importer
// (mesh_import.cpp) finds and decodes the textures; the voxeliser asks for the colour at each
// crossing of a textured triangle (mesh_import_voxeliser.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace pv::interchange::detail {

struct Triangle;

// How texture coordinates outside 0..1 are brought back (glTF's sampler, Assimp's map modes).
enum class TextureWrap { kRepeat, kClamp, kMirror };

// \brief An image, RGBA8, sRGB-encoded as glTF and OBJ textures are, rows from the top.
struct Texture {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
    TextureWrap wrap_u = TextureWrap::kRepeat, wrap_v = TextureWrap::kRepeat;

    // The texel under `uv`, nearest (no filtering): u = 0 is the left column, v = 0 the bottom row
    // (Assimp's convention for every format; its glTF reader flips glTF's v). Channels 0..1, sRGB.
    // A coordinate that is not finite reads texel (0, 0).
    glm::vec4 texel(glm::vec2 uv) const;
};

// Decodes a PNG or JPEG (its header checked first: at most kMaxTexturePixels, and `pixels_left`
// of the import's kMaxImportTexturePixels). Throws MeshImportError whose text starts with `what`.
Texture decode_texture(std::string_view bytes, const std::string& what, uint64_t pixels_left);

// A texture Assimp holds uncompressed (aiTexel, BGRA8), `width` x `height`, rows from the top.
Texture texture_from_bgra8(const uint8_t* bgra, uint32_t width, uint32_t height);

// The colour of the textured triangle `t` at `point` (world metres, on the triangle): its texel at
// the interpolated texture coordinates times `base` (the vertex colours interpolated there),
// multiplied in linear light, as glTF defines the base colour; sRGB-encoded, alpha 1.
glm::vec4 textured_colour(const Triangle& t, const glm::dvec3& point, const glm::vec4& base);

}  // namespace pv::interchange::detail
