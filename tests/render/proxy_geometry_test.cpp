// The proxy geometry: every eye ray that meets the near-truncated box crosses exactly one of its
// triangles, whether the eye is outside the box, inside it, or the box straddles the near plane.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "polyvox/render/svo_draw.h"

namespace pv::render::test {
namespace {

// Moller-Trumbore, counting hits with t > 0.
bool crosses(glm::vec3 o, glm::vec3 d, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-12f) return false;
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, p) / det;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
    return u >= 0.0f && v >= 0.0f && u + v <= 1.0f && t > 0.0f;
}

struct Case {
    const char* name;
    glm::vec3 eye, target;
    float near;
};

void check_rays(const Case& c) {
    SvoInstance svo{SvoId{0}, glm::vec3(-0.32f, 0.68f, -0.32f),
                    glm::angleAxis(0.5f, glm::normalize(glm::vec3(1, 2, 0))), 0.01f};
    const View view = look_at(c.eye, c.target, 1.2f, 64, 48, c.near);
    const SvoDraw draw = make_svo_draw(svo, 6, view);
    std::vector<ProxyVertex> tris;
    append_proxy(draw, tris);
    ASSERT_EQ(tris.size() % 3, 0u);
    for (const ProxyVertex& v : tris) {
        EXPECT_EQ(v.slot, 0u);
        // Every vertex lies on the box (or on the cap, inside it) and in front of the cap plane.
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(v.svo_position[k], -1e-3f);
            EXPECT_LE(v.svo_position[k], draw.extent + 1e-3f);
        }
        EXPECT_GE(glm::dot(draw.near_svo, glm::vec4(v.svo_position, 1.0f)), -1e-4f) << c.name;
    }
    const glm::mat4 world_from_clip = glm::inverse(view.projection * view.view);
    const glm::mat4 svo_from_world = glm::inverse(world_from_svo(svo));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.98f, 0.98f);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec4 far = world_from_clip * glm::vec4(u(rng), u(rng), 1.0f, 1.0f);
        const glm::vec3 o = glm::vec3(svo_from_world * glm::vec4(c.eye, 1.0f));
        const glm::vec3 d =
            glm::normalize(glm::vec3(svo_from_world * glm::vec4(glm::vec3(far) / far.w, 1.0f)) - o);
        int crossings = 0;
        for (size_t t = 0; t < tris.size(); t += 3)
            crossings +=
                crosses(o, d, tris[t].svo_position, tris[t + 1].svo_position, tris[t + 2].svo_position);
        // The truncated box, directly: slab test from the cap plane on.
        const glm::vec3 inv = 1.0f / d, ta = -o * inv, tb = (glm::vec3(draw.extent) - o) * inv;
        const glm::vec3 tn = glm::min(ta, tb), tf = glm::max(ta, tb);
        const float dn = glm::dot(glm::vec3(draw.near_svo), d);
        const float t_cap =
            dn > 0.0f ? -(glm::dot(glm::vec3(draw.near_svo), o) + draw.near_svo.w) / dn : 3e38f;
        const float t0 = std::max({tn.x, tn.y, tn.z, t_cap}), t1 = std::min({tf.x, tf.y, tf.z});
        const bool inside = t0 < t1;
        // Rays grazing an edge may meet two triangles sharing it; the rasteriser's fill rule
        // keeps one. Only a ray well inside or well outside must give exactly 1 or 0.
        if (std::fabs(t1 - t0) < 1e-2f) continue;
        EXPECT_EQ(crossings, inside ? 1 : 0) << c.name << " ray " << i;
        hits += inside;
    }
    EXPECT_GT(hits, 100) << c.name;
}

TEST(ProxyGeometry, EyeOutsideTheBox) {
    check_rays({"outside", {0.9f, 1.6f, 1.4f}, {0.0f, 1.0f, 0.0f}, 0.05f});
}

TEST(ProxyGeometry, EyeInsideTheBox) {
    check_rays({"inside", {0.05f, 1.05f, 0.02f}, {0.2f, 0.9f, -1.0f}, 0.05f});
}

TEST(ProxyGeometry, BoxStraddlesTheNearPlane) {
    // A near plane far enough out to cut through the box while the eye is outside it.
    check_rays({"straddling", {0.0f, 1.0f, 0.9f}, {0.0f, 1.0f, 0.0f}, 0.7f});
}

TEST(ProxyGeometry, BoxBehindTheEyeHasNoTriangles) {
    SvoInstance svo{SvoId{0}, glm::vec3(0.0f, 0.0f, 5.0f), glm::quat(1, 0, 0, 0), 0.01f};
    const View view = look_at({0, 0, 0}, {0, 0, -1}, 1.0f, 64, 48);
    std::vector<ProxyVertex> tris;
    append_proxy(make_svo_draw(svo, 6, view), tris);
    EXPECT_TRUE(tris.empty());
}

TEST(DrawOrder, FarthestFirst) {
    const View view = look_at({0, 0, 0}, {0, 0, -1}, 1.0f, 64, 48);
    std::vector<SvoDraw> draws;
    for (float z : {-2.0f, -6.0f, -4.0f})
        draws.push_back(make_svo_draw({SvoId{0}, glm::vec3(0, 0, z), glm::quat(1, 0, 0, 0), 0.01f}, 4, view));
    EXPECT_EQ(draw_order(draws), (std::vector<size_t>{1, 2, 0}));
}

}  // namespace
}  // namespace pv::render::test
