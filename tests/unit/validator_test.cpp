// The validator on hand-built snapshots, without a device.
#include <gtest/gtest.h>

#include "polyvox/voxel_state/validator.h"

namespace pv {
namespace {

pv_node free_node(uint32_t headward, uint32_t tailward) {
    pv_node n{};
    n.meta = PV_META_FREE;
    for (uint32_t& c : n.child) c = PV_NONE;
    n.child[PV_LINK_HEADWARD] = headward;
    n.child[PV_LINK_TAILWARD] = tailward;
    return n;
}

// Node 0 is the root of SVO 0 with child 1; nodes 2..5 are free list 0 (middle at 3, 2 after it),
// set 1 is empty.
VoxelStateSnapshot small_state() {
    VoxelStateSnapshot s;
    s.nodes.resize(6);
    s.nodes[0] = free_node(PV_NONE, PV_NONE);
    s.nodes[0].meta = PV_META_MIXED;
    s.nodes[0].child[0] = PV_NONE;
    s.nodes[0].child[1] = PV_NONE;
    s.nodes[0].child[5] = 1;
    s.nodes[1] = free_node(PV_NONE, PV_NONE);
    s.nodes[1].meta = PV_META_SOLID;
    s.nodes[2] = free_node(PV_NONE, 3);
    s.nodes[3] = free_node(2, 4);
    s.nodes[4] = free_node(3, 5);
    s.nodes[5] = free_node(4, PV_NONE);
    s.heads = {0, PV_NONE};
    s.heap = {pv_heap_set{2, 3, 4, 2}, pv_heap_set{PV_NONE, PV_NONE, 0, 0}};
    return s;
}

TEST(Validator, ACorrectStateIsClean) {
    const ValidationReport r = validate(small_state());
    EXPECT_TRUE(r.ok()) << r.to_string();
    EXPECT_EQ(r.used_nodes, 2u);
    EXPECT_EQ(r.free_nodes, 4u);
}

TEST(Validator, ReportsASharedChildNamingBothParents) {
    VoxelStateSnapshot s = small_state();
    s.nodes[1].child[4] = 5;  // a free node used as a child
    const ValidationReport r = validate(s);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.to_string().find("node 5 is child 4 of node 1 (SVO 0) and is also on free list 0"),
              std::string::npos)
        << r.to_string();
}

TEST(Validator, ReportsAFreeNodeMarkedUsed) {
    VoxelStateSnapshot s = small_state();
    s.nodes[4].meta = PV_META_SOLID;
    EXPECT_NE(validate(s).to_string().find("node 4 is on free list 0 but its meta is 1"), std::string::npos);
}

TEST(Validator, ReportsAnEmptySetWithAHead) {
    VoxelStateSnapshot s = small_state();
    s.heap[1].middle = 3;
    EXPECT_NE(validate(s).to_string().find("free list 1 is empty"), std::string::npos);
}

TEST(Validator, ReportsARootOutOfRange) {
    VoxelStateSnapshot s = small_state();
    s.heads[1] = 99;
    EXPECT_NE(validate(s).to_string().find("SVO 1's root 99 is out of range"), std::string::npos);
}

TEST(Validator, CapsTheNumberOfViolations) {
    VoxelStateSnapshot s;
    s.nodes.resize(1000);
    s.heads.assign(1000, PV_NONE);
    for (uint32_t i = 0; i < 1000; ++i) s.heads[i] = 5000 + i;  // every root out of range
    const ValidationReport r = validate(s);
    EXPECT_EQ(r.violations.size(), kMaxViolations + 1);
    EXPECT_NE(r.violations.back().find("more"), std::string::npos);
}

}  // namespace
}  // namespace pv
