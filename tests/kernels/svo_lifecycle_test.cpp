// Creating an SVO allocates its root; deleting one frees its whole subtree.
#include "support/test_runtime.h"

namespace pv {
namespace {

// Grows a full subtree of `levels` below `node` on the host, taking nodes off free lists 0 and 1
// by hand, so deletion has a real tree to free.
void grow_on_host(VoxelStateSnapshot& s, uint32_t node, int levels) {
    if (levels == 0) return;
    for (int c = 0; c < 8; ++c) {
        pv_heap_set& set = s.heap[c % 2];
        ASSERT_NE(set.head, PV_NONE);
        const uint32_t child = set.head;
        const uint32_t next = s.nodes[child].child[PV_LINK_TAILWARD];
        set.head = next;
        --set.length;
        if (next != PV_NONE) s.nodes[next].child[PV_LINK_HEADWARD] = PV_NONE;
        if (set.middle == child) {
            set.middle = next;
            --set.after_middle;
        }
        s.nodes[child] = pv_node{};
        s.nodes[child].meta = PV_META_SOLID;
        for (uint32_t& g : s.nodes[child].child) g = PV_NONE;
        s.nodes[node].child[c] = child;
        s.nodes[node].meta = PV_META_MIXED;
        grow_on_host(s, child, levels - 1);
    }
}

TEST(SvoLifecycle, CreateAllocatesARootAndDeleteFreesTheSubtree) {
    VoxelState state(test::runtime(), {.capacity_nodes = 4000, .heap_sets = 8, .max_svos = 3});
    const SvoId a = state.create_svo();
    const SvoId b = state.create_svo();
    EXPECT_NE(a, b);
    EXPECT_NE(state.root(a), state.root(b));
    EXPECT_EQ(state.free_nodes(), 3998u);
    PV_EXPECT_VALID(state);
    const VoxelStateSnapshot fresh = state.snapshot();
    EXPECT_EQ(fresh.nodes[state.root(a)].meta, PV_META_EMPTY);
    for (uint32_t c : fresh.nodes[state.root(a)].child) EXPECT_EQ(c, PV_NONE);

    VoxelStateSnapshot grown = state.snapshot();
    grow_on_host(grown, state.root(a), 3);  // 8 + 64 + 512 nodes
    state.restore(grown);
    PV_EXPECT_VALID(state);
    EXPECT_EQ(state.free_nodes(), 3998u - 584u);

    const VoxelStateSnapshot before_delete = state.snapshot();
    state.delete_svo(a);
    PV_EXPECT_VALID(state);
    EXPECT_EQ(state.free_nodes(), 3999u);
    EXPECT_EQ(state.svos(), std::vector<SvoId>{b});
    EXPECT_THROW(state.root(a), std::invalid_argument);
    EXPECT_THROW(state.delete_svo(a), std::invalid_argument);

    // The 585 freed nodes are dealt over all eight sets, not piled on one.
    const VoxelStateSnapshot after = state.snapshot();
    for (size_t i = 0; i < after.heap.size(); ++i) {
        const uint32_t gained = after.heap[i].length - before_delete.heap[i].length;
        EXPECT_GE(gained, 585u / 8) << "set " << i;
        EXPECT_LE(gained, 585u / 8 + 1) << "set " << i;
    }

    // The freed slot is reused.
    const SvoId c = state.create_svo();
    EXPECT_EQ(c.slot, a.slot);
    PV_EXPECT_VALID(state);
}

TEST(SvoLifecycle, RunningOutOfSlotsOrNodesIsAClearError) {
    VoxelState slots(test::runtime(), {.capacity_nodes = 100, .heap_sets = 2, .max_svos = 2});
    slots.create_svo();
    slots.create_svo();
    EXPECT_THROW(slots.create_svo(), OutOfNodes);
    PV_EXPECT_VALID(slots);

    VoxelState nodes(test::runtime(), {.capacity_nodes = 2, .heap_sets = 2, .max_svos = 4});
    nodes.create_svo();
    nodes.create_svo();
    try {
        nodes.create_svo();
        FAIL() << "a third root cannot fit in two nodes";
    } catch (const OutOfNodes& e) {
        EXPECT_NE(std::string(e.what()).find("no free node"), std::string::npos) << e.what();
    }
    PV_EXPECT_VALID(nodes);
    EXPECT_EQ(nodes.svos().size(), 2u);
}

}  // namespace
}  // namespace pv
