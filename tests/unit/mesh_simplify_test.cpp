// Export simplification (mesh_simplify.h): a painted 0.3 m ball simplified to a tenth of its
// triangles stays closed and outward, keeps its volume and bounds, and its kept vertices keep their
// colours. The oracle is the test's own: edges counted by position, volume by the divergence
// theorem, bounds and colours compared with the unsimplified mesh; nothing goes through
// meshoptimizer or simplify_mesh's own checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "polyvox/interchange/layer.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/mesh_simplify.h"

namespace pv::interchange {
namespace {

constexpr float kVoxel = 0.3f / 74.0f;  // a ball 74 voxels across is 0.3 m

// The ball of radius 37 voxels, red above its centre and blue below, as exported.
Mesh painted_ball() {
    std::vector<LeafVoxel> ball;
    for (uint32_t k = 0; k < 80; ++k)
        for (uint32_t j = 0; j < 80; ++j)
            for (uint32_t i = 0; i < 80; ++i) {
                const float x = float(i) + 0.5f - 40, y = float(j) + 0.5f - 40, z = float(k) + 0.5f - 40;
                if (x * x + y * y + z * z <= 37.0f * 37.0f)
                    ball.push_back({i, j, k, y > 0 ? 0xFF0000FFu : 0xFFFF0000u, {0, 0, 0}});
            }
    Layer layer;
    layer.voxel_size = kVoxel;
    return extract_surface(ball, &layer);
}

using Point = std::tuple<float, float, float>;
Point point(glm::vec3 p) { return {p.x, p.y, p.z}; }

// Whether every edge, with vertices told apart by position, is used by exactly two triangles,
// once in each direction.
bool closed_and_consistent(const Mesh& m) {
    std::map<Point, uint32_t> ids;
    const auto id = [&](uint32_t v) {
        return ids.emplace(point(m.positions[v]), uint32_t(ids.size())).first->second;
    };
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++directed[{id(m.indices[t + k]), id(m.indices[t + (k + 1) % 3])}];
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
    }
    return !directed.empty();
}

// The signed volume by the divergence theorem: positive when the triangles face outward.
double signed_volume(const Mesh& m) {
    double v = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
            c(m.positions[m.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

std::pair<glm::vec3, glm::vec3> bounds(const Mesh& m) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (uint32_t i : m.indices) {
        lo = glm::min(lo, m.positions[i]);
        hi = glm::max(hi, m.positions[i]);
    }
    return {lo, hi};
}

TEST(MeshSimplify, ABallToATenthStaysClosedOutwardAndTheSameSize) {
    const Mesh original = painted_ball();
    ASSERT_TRUE(closed_and_consistent(original));
    Mesh simplified = original;
    const SimplifyReport report = simplify_mesh(simplified, {.ratio = 0.1f});  // the default error bound
    EXPECT_FALSE(report.kept_input);
    EXPECT_EQ(report.triangles_before, original.triangles());
    EXPECT_EQ(report.triangles_after, simplified.triangles());
    EXPECT_LT(double(simplified.triangles()), 0.15 * double(original.triangles()))
        << original.triangles() << " -> " << simplified.triangles();
    EXPECT_GT(simplified.triangles(), 100u);
    EXPECT_TRUE(closed_and_consistent(simplified));
    const double before = signed_volume(original), after = signed_volume(simplified);
    EXPECT_GT(after, 0.0) << "outward";
    EXPECT_NEAR(after, before, 0.02 * before);
    const auto [lo0, hi0] = bounds(original);
    const auto [lo1, hi1] = bounds(simplified);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo1[a], lo0[a], kVoxel) << "axis " << a;
        EXPECT_NEAR(hi1[a], hi0[a], kVoxel) << "axis " << a;
    }
    EXPECT_LE(report.error, 0.02 * 0.3 * 1.01) << "within the bound: 2 % of the extent";
    // Every vertex kept is one of the original's, with its colour and normal; none is left unused.
    ASSERT_EQ(simplified.colours.size(), simplified.positions.size());
    ASSERT_EQ(simplified.normals.size(), simplified.positions.size());
    std::map<Point, size_t> original_vertex;
    for (size_t v = 0; v < original.positions.size(); ++v)
        original_vertex.emplace(point(original.positions[v]), v);
    std::vector<bool> used(simplified.positions.size(), false);
    for (uint32_t i : simplified.indices) used.at(i) = true;
    for (size_t v = 0; v < simplified.positions.size(); ++v) {
        ASSERT_TRUE(used[v]) << "vertex " << v << " is unused";
        const auto it = original_vertex.find(point(simplified.positions[v]));
        ASSERT_NE(it, original_vertex.end()) << "vertex " << v << " is not one of the original's";
        EXPECT_EQ(simplified.colours[v], original.colours[it->second]);
        EXPECT_EQ(simplified.normals[v], original.normals[it->second]);
    }
}

TEST(MeshSimplify, TheMenusOneVoxelBoundKeepsTheBallWithinAPercent) {
    const Mesh original = painted_ball();
    Mesh simplified = original;
    const SimplifyReport report = simplify_mesh(simplified, menu_export_simplify(kVoxel));
    EXPECT_LT(simplified.triangles(), original.triangles() / 4);
    EXPECT_LE(report.error, kVoxel * 1.01);
    EXPECT_TRUE(closed_and_consistent(simplified));
    EXPECT_NEAR(signed_volume(simplified), signed_volume(original), 0.01 * signed_volume(original));
    // No vertex of the original is farther than a voxel from the simplified surface's sphere: its
    // triangles' centroids stay within a voxel of the voxel ball's radius.
    const glm::dvec3 centre(40.0 * kVoxel);
    for (size_t t = 0; t < simplified.indices.size(); t += 3) {
        const glm::dvec3 c = (glm::dvec3(simplified.positions[simplified.indices[t]]) +
                              glm::dvec3(simplified.positions[simplified.indices[t + 1]]) +
                              glm::dvec3(simplified.positions[simplified.indices[t + 2]])) /
                             3.0;
        ASSERT_NEAR(glm::length(c - centre), 37.0 * kVoxel, 1.5 * kVoxel) << "triangle " << t / 3;
    }
}

TEST(MeshSimplify, ABoxsFlatFacesSimplifyAndStayClosed) {
    // 60 x 40 x 20 voxels: flat faces, where meshoptimizer 0.18 leaves fins and edges shared by
    // four triangles at some targets (simplify_mesh steps around them). The volume is the box's.
    std::vector<LeafVoxel> box;
    for (uint32_t k = 0; k < 20; ++k)
        for (uint32_t j = 0; j < 40; ++j)
            for (uint32_t i = 0; i < 60; ++i) box.push_back({i, j, k, 0xFF808080u, {0, 0, 0}});
    Layer layer;
    layer.voxel_size = 0.001f;
    const Mesh original = extract_surface(box, &layer);
    ASSERT_TRUE(closed_and_consistent(original));
    Mesh simplified = original;
    simplify_mesh(simplified, {.ratio = 0.1f});
    EXPECT_LE(double(simplified.triangles()), 0.1 * double(original.triangles()) + 2)
        << original.triangles() << " -> " << simplified.triangles();
    EXPECT_TRUE(closed_and_consistent(simplified));
    EXPECT_NEAR(signed_volume(simplified), 0.060 * 0.040 * 0.020, 1e-3 * 0.060 * 0.040 * 0.020);
    const auto [lo, hi] = bounds(simplified);
    EXPECT_NEAR(lo.x, 0.0f, 1e-6f);
    EXPECT_NEAR(hi.x, 0.060f, 1e-6f);
    EXPECT_NEAR(hi.z, 0.020f, 1e-6f);
}

TEST(MeshSimplify, OptionsOutsideTheirRangesAreRefused) {
    Mesh m = painted_ball();
    EXPECT_THROW(simplify_mesh(m, {.ratio = 1.5f, .max_error = 1e-2f}), MeshExportError);
    EXPECT_THROW(simplify_mesh(m, {.ratio = std::nanf(""), .max_error = 1e-2f}), MeshExportError);
    EXPECT_THROW(simplify_mesh(m, {.ratio = 0.5f, .max_error = -1.0f}), MeshExportError);
    Mesh empty;
    EXPECT_EQ(simplify_mesh(empty, {}).triangles_after, 0u);
}

}  // namespace
}  // namespace pv::interchange
