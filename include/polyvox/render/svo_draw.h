// svo_draw.h — the per-SVO, per-eye quantities both tracers use (GPU uniforms, CPU reference),
// computed once here so they agree, and the proxy geometry: the SVO's box truncated by the near
// plane, as triangles whose vertices carry SVO coordinates and the SVO's Head Buffer slot.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/render/view.h"

namespace pv::render {

struct SvoDraw {
    glm::mat4 clip_from_svo{1.0f};
    glm::mat4 view_from_svo{1.0f};
    glm::vec3 eye_svo{0.0f};    // the eye in SVO coordinates
    glm::vec4 near_svo{0.0f};   // the cap plane: dot(near_svo, (p, 1)) >= 0 in front of it
    glm::vec3 light_svo{0.0f};  // unit direction toward the key light, SVO axes
    glm::vec3 up_svo{0.0f};     // world up, SVO axes
    float pixel_angle = 0.0f;   // cone spread per unit distance (radians per pixel)
    float extent = 0.0f;        // 2^depth: the box is [0, extent)^3
    float view_depth = 0.0f;    // distance of the box centre along the view axis, for sorting
    uint32_t depth = 0;
    uint32_t slot = PV_NONE;  // Head Buffer index
};

// The near plane is moved this fraction of its distance forward for the cap, so that the GPU's
// own near clipping never cuts into the cap polygon.
inline constexpr float kCapOffset = 1e-3f;

SvoDraw make_svo_draw(const SvoInstance& svo, uint32_t depth, const View& view);

// Indices of `draws` back to front (farthest box centre first): the order both tracers composite
// SVOs in, with a depth test deciding where boxes interpenetrate.
std::vector<size_t> draw_order(const std::vector<SvoDraw>& draws);

struct ProxyVertex {
    glm::vec3 svo_position;
    uint32_t slot;
};
static_assert(sizeof(ProxyVertex) == 16);

// The front faces of the box (those facing the eye) clipped to the far side of the cap plane,
// plus the cap polygon where the plane cuts the box: every eye ray that meets the truncated
// box crosses exactly one of these triangles. Appends to `out`.
void append_proxy(const SvoDraw& draw, std::vector<ProxyVertex>& out);

}  // namespace pv::render
