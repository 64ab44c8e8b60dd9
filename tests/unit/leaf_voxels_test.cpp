// leaf_voxels and count_tree_nodes (leaf_voxels.h) on hand-built snapshots, without a device.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv {
namespace {

pv_node node(uint8_t meta, uint32_t rgba = 0, pv_u8 s0 = 0, pv_u8 s1 = 0, pv_u8 s2 = 0) {
    pv_node n{};
    n.meta = meta;
    n.surface[0] = s0;
    n.surface[1] = s1;
    n.surface[2] = s2;
    n.attr[PV_ATTR_COLOUR] = rgba;
    n.attr[PV_ATTR_COVERAGE] = meta == PV_META_SOLID ? PV_COVERAGE_FULL : 0;
    for (uint32_t& c : n.child) c = PV_NONE;
    return n;
}

VoxelStateSnapshot snapshot_of(std::vector<pv_node> nodes) {
    VoxelStateSnapshot s;
    s.nodes = std::move(nodes);
    s.heads = {0};
    return s;
}

std::string thrown(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth) {
    try {
        leaf_voxels(s, root, depth);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

TEST(LeafVoxels, ACollapsedSolidNodeAtLevelOneExpandsToEightVoxels) {
    // Depth 2: the root (4^3 voxels) has child 3 (x = 1, y = 1, z = 0), SOLID, covering [2, 4) x [2, 4) x [0,
    // 2).
    std::vector<pv_node> nodes = {node(PV_META_MIXED, 0x11223344u),
                                  node(PV_META_SOLID, 0xFF00FF00u, 10, 20, 30)};
    nodes[0].child[3] = 1;
    const std::vector<LeafVoxel> v = leaf_voxels(snapshot_of(nodes), 0, 2);
    ASSERT_EQ(v.size(), 8u);
    size_t n = 0;
    for (uint32_t i = 2; i < 4; ++i)
        for (uint32_t j = 2; j < 4; ++j)
            for (uint32_t k = 0; k < 2; ++k, ++n) {
                EXPECT_EQ(v[n].i, i);
                EXPECT_EQ(v[n].j, j);
                EXPECT_EQ(v[n].k, k);
                EXPECT_EQ(v[n].rgba, 0xFF00FF00u);
                EXPECT_EQ(v[n].surface[0], 10);
                EXPECT_EQ(v[n].surface[1], 20);
                EXPECT_EQ(v[n].surface[2], 30);
            }
    EXPECT_EQ(count_tree_nodes(snapshot_of(nodes), 0), 2u);
}

TEST(LeafVoxels, ASolidRootFillsTheWholeGrid) {
    const std::vector<LeafVoxel> v = leaf_voxels(snapshot_of({node(PV_META_SOLID, 7u)}), 0, 3);
    ASSERT_EQ(v.size(), 512u);
    EXPECT_EQ(v.front(), (LeafVoxel{0, 0, 0, 7u, {0, 0, 0}}));
    EXPECT_EQ(v.back(), (LeafVoxel{7, 7, 7, 7u, {0, 0, 0}}));
    EXPECT_EQ(v[1].k, 1u);  // sorted by (i, j, k): k varies fastest
}

TEST(LeafVoxels, EmptyTreesHaveNoVoxels) {
    EXPECT_TRUE(leaf_voxels(snapshot_of({node(PV_META_EMPTY)}), 0, 4).empty());
    EXPECT_TRUE(leaf_voxels(snapshot_of({node(PV_META_MIXED)}), 0, 4).empty());  // MIXED, no children
    // MIXED and EMPTY leaves are empty.
    std::vector<pv_node> nodes = {node(PV_META_MIXED), node(PV_META_MIXED, 5u), node(PV_META_EMPTY, 6u)};
    nodes[0].child[0] = 1;
    nodes[0].child[7] = 2;
    EXPECT_TRUE(leaf_voxels(snapshot_of(nodes), 0, 1).empty());
}

TEST(LeafVoxels, MixedNodesRecurseIntoTheirOctants) {
    // Depth 3. Root -> child 5 (x = 1, y = 0, z = 1): the cube at (4, 0, 4) of side 4.
    //   its child 6 (x = 0, y = 1, z = 1): (4, 2, 6), side 2, MIXED
    //     its child 7: leaf (5, 3, 7), SOLID; its child 0: leaf (4, 2, 6), EMPTY
    //   its child 1 (x = 1): (6, 0, 4), side 2, SOLID: 8 voxels
    std::vector<pv_node> nodes = {node(PV_META_MIXED), node(PV_META_MIXED),
                                  node(PV_META_MIXED), node(PV_META_SOLID, 0xAAu, 1, 2, 3),
                                  node(PV_META_EMPTY), node(PV_META_SOLID, 0xBBu)};
    nodes[0].child[5] = 1;
    nodes[1].child[6] = 2;
    nodes[2].child[7] = 3;
    nodes[2].child[0] = 4;
    nodes[1].child[1] = 5;
    const VoxelStateSnapshot s = snapshot_of(nodes);
    const std::vector<LeafVoxel> v = leaf_voxels(s, 0, 3);
    ASSERT_EQ(v.size(), 9u);
    EXPECT_EQ(v[0], (LeafVoxel{5, 3, 7, 0xAAu, {1, 2, 3}}));  // i = 5 sorts before i = 6
    for (size_t n = 1; n < 9; ++n) {
        EXPECT_GE(v[n].i, 6u);
        EXPECT_LE(v[n].j, 1u);
        EXPECT_GE(v[n].k, 4u);
        EXPECT_LE(v[n].k, 5u);
        EXPECT_EQ(v[n].rgba, 0xBBu);
    }
    for (size_t n = 1; n < v.size(); ++n)
        EXPECT_TRUE(std::tie(v[n - 1].i, v[n - 1].j, v[n - 1].k) < std::tie(v[n].i, v[n].j, v[n].k));
    EXPECT_EQ(count_tree_nodes(s, 0), 6u);
    EXPECT_EQ(count_tree_nodes(s, 1), 5u);
    EXPECT_EQ(count_tree_nodes(s, 3), 1u);
}

TEST(LeafVoxels, AnSvoRootedAnywhereInTheSnapshot) {
    std::vector<pv_node> nodes = {node(PV_META_FREE), node(PV_META_FREE), node(PV_META_MIXED),
                                  node(PV_META_SOLID, 9u)};
    nodes[2].child[2] = 3;  // y = 1
    const std::vector<LeafVoxel> v = leaf_voxels(snapshot_of(nodes), 2, 1);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0], (LeafVoxel{0, 1, 0, 9u, {0, 0, 0}}));
}

TEST(LeafVoxels, BrokenTreesThrowNamingTheNode) {
    std::vector<pv_node> nodes = {node(PV_META_SOLID), node(PV_META_SOLID)};
    nodes[0].child[0] = 1;
    EXPECT_EQ(thrown(snapshot_of(nodes), 0, 2), "leaf_voxels: node 0 (level 0) is SOLID but has children");
    nodes[0].meta = PV_META_MIXED;
    nodes[0].child[1] = 9;
    EXPECT_EQ(thrown(snapshot_of(nodes), 0, 2),
              "leaf_voxels: node 0 (level 0) has child index 9, out of range (2 nodes)");
    nodes[0].child[1] = PV_NONE;
    nodes[1].meta = PV_META_FREE;
    EXPECT_EQ(thrown(snapshot_of(nodes), 0, 2),
              "leaf_voxels: node 1 (level 1) is FREE but reachable from the root");
    nodes[1].meta = PV_META_MIXED;
    nodes[1].child[4] = 0;  // a cycle
    EXPECT_EQ(thrown(snapshot_of(nodes), 0, 2),
              "leaf_voxels: node 0 (level 2) is reached twice (a cycle or a shared node)");
    EXPECT_THROW(count_tree_nodes(snapshot_of(nodes), 0), std::runtime_error);
    nodes[1].child[4] = PV_NONE;
    nodes[1].child[2] = 0;  // at depth 1, node 1 is a leaf: children there are an error of their own
    EXPECT_NE(thrown(snapshot_of(nodes), 0, 1).find("is at the leaf level but has children"),
              std::string::npos);
    nodes[1] = node(PV_META_EMPTY);
    nodes[1].meta = 7;
    EXPECT_EQ(thrown(snapshot_of(nodes), 0, 2),
              "leaf_voxels: node 1 (level 1) has meta 7, which is no known value");
    EXPECT_THROW(leaf_voxels(snapshot_of(nodes), 5, 2), std::out_of_range);
    EXPECT_THROW(leaf_voxels(snapshot_of(nodes), 0, 0), std::out_of_range);
    EXPECT_THROW(leaf_voxels(snapshot_of(nodes), 0, 21), std::out_of_range);
    EXPECT_THROW(count_tree_nodes(snapshot_of(nodes), PV_NONE), std::out_of_range);
}

}  // namespace
}  // namespace pv
