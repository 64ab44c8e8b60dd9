// The validator catches hand-corrupted buffers read back from the device, each in words.
#include <functional>

#include "support/test_runtime.h"

namespace pv {
namespace {

struct Corruption {
    const char* name;
    std::function<void(VoxelStateSnapshot&, uint32_t root)> damage;
    const char* expected;  // a phrase the report must contain
};

class ValidatorCatches : public ::testing::TestWithParam<Corruption> {};

TEST_P(ValidatorCatches, CorruptedBuffers) {
    VoxelState state(test::runtime(), {.capacity_nodes = 64, .heap_sets = 4, .max_svos = 2});
    const uint32_t root = state.root(state.create_svo());
    ASSERT_TRUE(validate(state.snapshot()).ok());

    VoxelStateSnapshot s = state.snapshot();
    GetParam().damage(s, root);
    state.restore(s);  // through the device and back, as a real corruption would be found
    const ValidationReport report = validate(state.snapshot());
    ASSERT_FALSE(report.ok()) << GetParam().name << " went unnoticed";
    EXPECT_NE(report.to_string().find(GetParam().expected), std::string::npos) << report.to_string();
}

// A node taken off free list 1 by hand: the head of set 1 becomes a child of the root.
uint32_t take_head(VoxelStateSnapshot& s, uint32_t set) {
    const uint32_t n = s.heap[set].head;
    s.heap[set].head = s.nodes[n].child[PV_LINK_TAILWARD];
    s.nodes[s.heap[set].head].child[PV_LINK_HEADWARD] = PV_NONE;
    --s.heap[set].length;
    return n;
}

INSTANTIATE_TEST_SUITE_P(
    Corruptions, ValidatorCatches,
    ::testing::Values(
        Corruption{"tree cycle",
                   [](VoxelStateSnapshot& s, uint32_t root) {
                       const uint32_t n = take_head(s, 1);
                       s.nodes[n] =
                           pv_node{PV_META_MIXED,
                                   {},
                                   {},
                                   {root, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE}};
                       s.nodes[root].child[2] = n;
                   },
                   "a cycle or shared node"},
        Corruption{"node both free and used",
                   [](VoxelStateSnapshot& s, uint32_t root) { s.nodes[root].child[3] = s.heap[2].head; },
                   "is child 3 of node"},
        Corruption{"bad middle link",
                   [](VoxelStateSnapshot& s, uint32_t) { s.heap[3].middle = s.heap[2].middle; },
                   "is not on its own list"},
        Corruption{"wrong count after the middle",
                   [](VoxelStateSnapshot& s, uint32_t) { s.heap[3].after_middle += 2; },
                   "links follow the middle link"},
        Corruption{"out-of-range child",
                   [](VoxelStateSnapshot& s, uint32_t root) { s.nodes[root].child[7] = 64; }, "out of range"},
        Corruption{"wrong length", [](VoxelStateSnapshot& s, uint32_t) { s.heap[0].length += 1; }, "holds"},
        Corruption{"free-list cycle",
                   [](VoxelStateSnapshot& s, uint32_t) {
                       const uint32_t head = s.heap[1].head;
                       const uint32_t second = s.nodes[head].child[PV_LINK_TAILWARD];
                       s.nodes[second].child[PV_LINK_TAILWARD] = head;
                   },
                   "has a cycle"},
        Corruption{"broken back link",
                   [](VoxelStateSnapshot& s, uint32_t) {
                       const uint32_t second = s.nodes[s.heap[2].head].child[PV_LINK_TAILWARD];
                       s.nodes[second].child[PV_LINK_HEADWARD] = PV_NONE;
                   },
                   "links headward"},
        Corruption{"leaked node", [](VoxelStateSnapshot& s, uint32_t) { take_head(s, 3); },
                   "neither reachable"}),
    [](const ::testing::TestParamInfo<Corruption>& p) {
        std::string name = p.param.name;
        for (char& c : name)
            if (!isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

}  // namespace
}  // namespace pv
