// mesh_import_texture.cpp — see mesh_import_texture.h.
#include "mesh_import_texture.h"

#include <algorithm>
#include <cmath>

#include "image_decoder.h"
#include "mesh_import_voxeliser.h"
#include "polyvox/core/srgb.h"
#include "polyvox/interchange/mesh_import.h"

namespace pv::interchange::detail {
namespace {

// A coordinate brought into [0, 1) (repeat, mirror) or [0, 1] (clamp), then to a texel index.
uint32_t texel_index(double t, TextureWrap wrap, uint32_t size) {
    switch (wrap) {
        case TextureWrap::kClamp:
            t = std::clamp(t, 0.0, 1.0);
            break;
        case TextureWrap::kMirror: {
            const double period = t - 2.0 * std::floor(t * 0.5);  // 0..2
            t = period > 1.0 ? 2.0 - period : period;
            break;
        }
        case TextureWrap::kRepeat:
            t -= std::floor(t);
            break;
    }
    return std::min(size - 1, uint32_t(std::max(0.0, std::floor(t * double(size)))));
}

}  // namespace

glm::vec4 Texture::texel(glm::vec2 uv) const {
    if (width == 0 || height == 0) return glm::vec4(1.0f);
    uint32_t x = 0, row = 0;
    if (std::isfinite(uv.x) && std::isfinite(uv.y)) {
        x = texel_index(double(uv.x), wrap_u, width);
        row = height - 1 - texel_index(double(uv.y), wrap_v, height);  // v = 0 is the bottom row
    }
    const uint8_t* p = &rgba[(size_t(row) * width + x) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
}

Texture decode_texture(std::string_view bytes, const std::string& what, uint64_t pixels_left) {
    Texture t;
    std::string reason;
    if (!image_header(bytes, t.width, t.height, reason)) throw MeshImportError(what + ": " + reason);
    const uint64_t pixels = uint64_t(t.width) * t.height;
    const auto size = [&] { return std::to_string(t.width) + " x " + std::to_string(t.height) + " pixels"; };
    if (pixels > kMaxTexturePixels)
        throw MeshImportError(what + ": it is " + size() + "; a texture may have at most " +
                              std::to_string(kMaxTexturePixels));
    if (pixels > pixels_left)
        throw MeshImportError(what + ": it is " + size() + ", and the mesh's textures would have more than " +
                              std::to_string(kMaxImportTexturePixels) + " in all");
    uint32_t w = 0, h = 0;
    if (!decode_image_rgba8(bytes, w, h, t.rgba, reason)) throw MeshImportError(what + ": " + reason);
    if (w != t.width || h != t.height)  // the header said otherwise: trust neither
        throw MeshImportError(what + ": its header and its pixels disagree on its size");
    return t;
}

Texture texture_from_bgra8(const uint8_t* bgra, uint32_t width, uint32_t height) {
    Texture t;
    t.width = width;
    t.height = height;
    t.rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < t.rgba.size(); i += 4) {
        t.rgba[i] = bgra[i + 2];
        t.rgba[i + 1] = bgra[i + 1];
        t.rgba[i + 2] = bgra[i];
        t.rgba[i + 3] = bgra[i + 3];
    }
    return t;
}

glm::vec4 textured_colour(const Triangle& t, const glm::dvec3& point, const glm::vec4& base) {
    // Barycentric weights of the point in the triangle's plane (the crossing lies on it).
    const glm::dvec3 a(t.p[0]), e1 = glm::dvec3(t.p[1]) - a, e2 = glm::dvec3(t.p[2]) - a, d = point - a;
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double d1 = glm::dot(d, e1), d2 = glm::dot(d, e2);
    const double det = d11 * d22 - d12 * d12;
    double w1 = 0.0, w2 = 0.0;
    if (det > 0.0) {
        w1 = std::clamp((d22 * d1 - d12 * d2) / det, 0.0, 1.0);
        w2 = std::clamp((d11 * d2 - d12 * d1) / det, 0.0, 1.0 - w1);
    }
    const glm::dvec2 uv =
        (1.0 - w1 - w2) * glm::dvec2(t.uv[0]) + w1 * glm::dvec2(t.uv[1]) + w2 * glm::dvec2(t.uv[2]);
    const glm::vec4 texel = t.texture->texel(glm::vec2(uv));
    if (base.r >= 1.0f && base.g >= 1.0f && base.b >= 1.0f) return {texel.r, texel.g, texel.b, 1.0f};
    glm::vec4 out(1.0f);
    for (int k = 0; k < 3; ++k) out[k] = linear_to_srgb(srgb_to_linear(texel[k]) * srgb_to_linear(base[k]));
    return out;
}

}  // namespace pv::interchange::detail
