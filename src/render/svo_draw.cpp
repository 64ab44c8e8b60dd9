#include "polyvox/render/svo_draw.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "polyvox/render/trace_constants.h"

namespace pv::render {
namespace {

glm::vec3 corner(int i, float extent) {
    return glm::vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)) * extent;
}

// Corners of each face in cyclic order, with its outward axis and side.
struct Face {
    std::array<int, 4> corners;
    int axis;
    int side;  // 0: the face at coordinate 0, outward -axis; 1: at extent, outward +axis
};
constexpr std::array<Face, 6> kFaces{{
    {{0, 2, 6, 4}, 0, 0},
    {{1, 3, 7, 5}, 0, 1},
    {{0, 1, 5, 4}, 1, 0},
    {{2, 3, 7, 6}, 1, 1},
    {{0, 1, 3, 2}, 2, 0},
    {{4, 5, 7, 6}, 2, 1},
}};

struct Clipper {
    std::array<glm::vec3, 8> svo;  // corner positions
    std::array<float, 8> s;        // signed distance past the cap plane (>= 0 kept), view units

    // Where edge a-b crosses the plane, computed with the lower corner first so the face and
    // the cap get bit-identical vertices and the proxy is watertight.
    glm::vec3 crossing(int a, int b) const {
        if (a > b) std::swap(a, b);
        const float t = s[a] / (s[a] - s[b]);
        return svo[a] + (svo[b] - svo[a]) * t;
    }
};

void fan(const std::vector<glm::vec3>& polygon, uint32_t slot, std::vector<ProxyVertex>& out) {
    for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        out.push_back({polygon[0], slot});
        out.push_back({polygon[i], slot});
        out.push_back({polygon[i + 1], slot});
    }
}

}  // namespace

SvoDraw make_svo_draw(const SvoInstance& svo, uint32_t depth, const View& view) {
    SvoDraw d;
    d.depth = depth;
    d.slot = svo.svo.slot;
    d.extent = float(1u << depth);
    d.view_from_svo = view.view * world_from_svo(svo);
    d.clip_from_svo = view.projection * d.view_from_svo;
    d.eye_svo = glm::vec3(glm::inverse(d.view_from_svo) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const float cap = near_distance(view.projection) * (1.0f + kCapOffset);
    // In eye space the kept half is -z - cap >= 0; a plane maps by the transpose of the point map.
    d.near_svo = glm::transpose(d.view_from_svo) * glm::vec4(0.0f, 0.0f, -1.0f, -cap);
    const glm::quat to_svo = glm::conjugate(svo.orientation);
    d.light_svo = glm::normalize(to_svo * glm::vec3(PV_LIGHT_DIR_X, PV_LIGHT_DIR_Y, PV_LIGHT_DIR_Z));
    d.up_svo = glm::normalize(to_svo * glm::vec3(0.0f, 1.0f, 0.0f));
    d.pixel_angle = pixel_angle(view);
    d.view_depth = -(d.view_from_svo * glm::vec4(glm::vec3(d.extent * 0.5f), 1.0f)).z;
    return d;
}

std::vector<size_t> draw_order(const std::vector<SvoDraw>& draws) {
    std::vector<size_t> order(draws.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return draws[a].view_depth > draws[b].view_depth; });
    return order;
}

void append_proxy(const SvoDraw& draw, std::vector<ProxyVertex>& out) {
    Clipper c;
    for (int i = 0; i < 8; ++i) {
        c.svo[i] = corner(i, draw.extent);
        c.s[i] = glm::dot(draw.near_svo, glm::vec4(c.svo[i], 1.0f));
    }
    if (std::all_of(c.s.begin(), c.s.end(), [](float v) { return v < 0.0f; })) return;  // behind the eye

    std::vector<glm::vec3> polygon;
    for (const Face& f : kFaces) {
        const float plane = f.side ? draw.extent : 0.0f;
        const float outward = f.side ? draw.eye_svo[f.axis] - plane : plane - draw.eye_svo[f.axis];
        if (!(outward > 0.0f)) continue;  // a back face: rays leave the box there
        polygon.clear();
        for (int k = 0; k < 4; ++k) {
            const int a = f.corners[size_t(k)], b = f.corners[size_t((k + 1) % 4)];
            const bool ka = c.s[a] >= 0.0f, kb = c.s[b] >= 0.0f;
            if (ka) polygon.push_back(c.svo[a]);
            if (ka != kb) polygon.push_back(c.crossing(a, b));
        }
        fan(polygon, draw.slot, out);
    }

    // The cap: where the plane cuts the box's edges, in order around their centre.
    polygon.clear();
    for (int a = 0; a < 8; ++a)
        for (int bit = 0; bit < 3; ++bit) {
            const int b = a | (1 << bit);
            if (b == a) continue;
            if ((c.s[a] >= 0.0f) != (c.s[b] >= 0.0f)) polygon.push_back(c.crossing(a, b));
        }
    if (polygon.size() < 3) return;
    std::vector<glm::vec2> eye_xy;
    glm::vec2 centre(0.0f);
    for (const glm::vec3& p : polygon) {
        eye_xy.push_back(glm::vec2(draw.view_from_svo * glm::vec4(p, 1.0f)));
        centre += eye_xy.back();
    }
    centre /= float(polygon.size());
    std::vector<size_t> order(polygon.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return std::atan2(eye_xy[a].y - centre.y, eye_xy[a].x - centre.x) <
               std::atan2(eye_xy[b].y - centre.y, eye_xy[b].x - centre.x);
    });
    std::vector<glm::vec3> sorted;
    for (size_t i : order) sorted.push_back(polygon[i]);
    fan(sorted, draw.slot, out);
}

}  // namespace pv::render
