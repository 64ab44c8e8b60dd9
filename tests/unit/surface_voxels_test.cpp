// SurfaceVoxels (surface_voxels.h) against expectations that do not share its code: the analytic
// surface of a cube, and a brute force over every leaf voxel (leaf_voxels, a separate walk, and a
// set of filled positions) on random trees. Plus the export of a SOLID root at depth 20: a
// 2^60-voxel cube, in bounded memory, as a cube.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "polyvox/interchange/mesh_export.h"
#include "polyvox/voxel_state/surface_voxels.h"

namespace pv {
namespace {

pv_node node(uint8_t meta, uint32_t rgba = 0) {
    pv_node n{};
    n.meta = meta;
    n.attr[PV_ATTR_COLOUR] = rgba;
    for (uint32_t& c : n.child) c = PV_NONE;
    return n;
}

VoxelStateSnapshot snapshot_of(std::vector<pv_node> nodes) {
    VoxelStateSnapshot s;
    s.nodes = std::move(nodes);
    s.heads = {0};
    return s;
}

// A random tree of `depth`: each child slot empty, SOLID (a leaf or a collapsed block) or MIXED.
uint32_t random_subtree(std::vector<pv_node>& nodes, std::mt19937& rng, uint32_t level, uint32_t depth) {
    const uint32_t index = uint32_t(nodes.size());
    nodes.push_back(node(PV_META_MIXED, 0xFF000000u | uint32_t(rng())));
    for (uint32_t c = 0; c < 8; ++c) {
        const uint32_t r = uint32_t(rng() % 8);
        if (r < 3) continue;  // empty
        if (r < 5 || level + 1 == depth) {
            const uint32_t leaf = uint32_t(nodes.size());
            nodes.push_back(node(PV_META_SOLID, 0xFF000000u | uint32_t(rng())));
            nodes[index].child[c] = leaf;
        } else {
            const uint32_t child = random_subtree(nodes, rng, level + 1, depth);
            nodes[index].child[c] = child;
        }
    }
    return index;
}

using Key = std::tuple<int64_t, int64_t, int64_t>;

TEST(SurfaceVoxels, ASolidRootIsACubeWhateverItsDepth) {
    const VoxelStateSnapshot s = snapshot_of({node(PV_META_SOLID, 0xFF00FF00u)});
    for (uint32_t level : {1u, 3u, 10u, 20u}) {
        const SurfaceVoxels surface(s, 0, 20, level);
        const uint64_t side = uint64_t{1} << level;
        EXPECT_EQ(surface.exposed_faces(), 6 * side * side) << "level " << level;
    }
    const SurfaceVoxels small(s, 0, 20, 3);
    // 8^3 voxels, of which the 6^3 inside touch no face.
    EXPECT_EQ(small.exposed_voxels().size(), 512u - 216u);
    EXPECT_TRUE(small.at(3, 3, 3).has_value());
    EXPECT_FALSE(small.at(8, 0, 0).has_value()) << "outside the cube";
    EXPECT_EQ(count_filled_voxels(s, 0, 20), uint64_t{1} << 60);
    const auto box = filled_bounds(s, 0, 20);
    ASSERT_TRUE(box.has_value());
    EXPECT_EQ(box->lo, glm::dvec3(0.0));
    EXPECT_EQ(box->hi, glm::dvec3(double(1 << 20)));
}

TEST(SurfaceVoxels, CountingStopsOnceTheLimitIsPassed) {
    const VoxelStateSnapshot s = snapshot_of({node(PV_META_SOLID)});
    EXPECT_GT(SurfaceVoxels(s, 0, 20, 20).exposed_faces(1000), 1000u);
}

TEST(SurfaceVoxels, MatchesABruteForceOverEveryVoxel) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 40; ++trial) {
        const uint32_t depth = 2 + trial % 4;
        std::vector<pv_node> nodes;
        random_subtree(nodes, rng, 0, depth);
        const VoxelStateSnapshot s = snapshot_of(nodes);

        std::set<Key> filled;
        for (const LeafVoxel& v : leaf_voxels(s, 0, depth)) filled.insert({v.i, v.j, v.k});
        uint64_t faces = 0;
        std::set<Key> exposed;
        for (const auto& [i, j, k] : filled) {
            const Key around[6] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                   {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
            for (const Key& n : around)
                if (!filled.count(n)) {
                    ++faces;
                    exposed.insert({i, j, k});
                }
        }
        const SurfaceVoxels surface(s, 0, depth, depth);
        EXPECT_EQ(surface.exposed_faces(), faces) << "trial " << trial;
        std::set<Key> got;
        for (const LeafVoxel& v : surface.exposed_voxels()) got.insert({v.i, v.j, v.k});
        EXPECT_EQ(got, exposed) << "trial " << trial;
        const int64_t side = int64_t{1} << depth;
        for (int64_t i = -1; i <= side; ++i)
            for (int64_t j = -1; j <= side; ++j)
                for (int64_t k = -1; k <= side; ++k)
                    ASSERT_EQ(surface.at(i, j, k).has_value(), filled.count({i, j, k}) == 1)
                        << "trial " << trial << " at " << i << "," << j << "," << k;
        EXPECT_EQ(count_filled_voxels(s, 0, depth), filled.size());
    }
}

TEST(SurfaceVoxels, ExportingASolidRootAtDepth20GivesACubeInBoundedMemory) {
    interchange::SceneData scene;
    interchange::SceneLayer layer;
    layer.layer.name = "solid";
    layer.layer.voxel_size = 1e-6f;  // 2^20 voxels of 1 um: a cube of 1.048576 m
    layer.depth = 20;
    layer.nodes = {node(PV_META_SOLID, 0xFFFFFFFFu)};
    scene.layers.push_back(layer);
    const std::vector<interchange::Mesh> meshes = interchange::scene_meshes(scene);
    ASSERT_EQ(meshes.size(), 1u);
    const interchange::Mesh& m = meshes.front();
    EXPECT_FALSE(m.coarsened) << "a solid block needs no finer level: nothing is lost";
    EXPECT_EQ(m.exported_depth, 1u) << "contoured at the coarsest level that holds the cube";
    EXPECT_EQ(m.triangles(), 48u) << "2 x 2 x 2 voxels: 24 faces";
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // The cube's corners: the layer's origin and 2^20 voxels along each axis, exactly (the
    // corners lie on the planes of the faces around them).
    const float side = 1e-6f * float(1 << 20);
    const float slack = 1e-5f;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo[a], 0.0f, slack);
        EXPECT_NEAR(hi[a], side, slack);
    }
}

}  // namespace
}  // namespace pv
