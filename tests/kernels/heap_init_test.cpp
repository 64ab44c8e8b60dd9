// Heap initialisation threads every node into balanced free lists with exact middle links.
#include <algorithm>

#include "support/test_runtime.h"

namespace pv {
namespace {

struct Shape {
    uint32_t capacity;
    uint32_t sets;
};

class HeapInit : public ::testing::TestWithParam<Shape> {};

TEST_P(HeapInit, EveryNodeIsOnOneBalancedList) {
    const Shape shape = GetParam();
    VoxelState state(test::runtime(),
                     {.capacity_nodes = shape.capacity, .heap_sets = shape.sets, .max_svos = 4});
    const VoxelStateSnapshot s = state.snapshot();
    const ValidationReport report = validate(s);
    ASSERT_TRUE(report.ok()) << report.to_string();
    EXPECT_EQ(report.free_nodes, shape.capacity);
    EXPECT_EQ(report.used_nodes, 0u);
    EXPECT_EQ(state.free_nodes(), shape.capacity);

    const auto [shortest, longest] =
        std::minmax_element(s.heap.begin(), s.heap.end(),
                            [](const pv_heap_set& a, const pv_heap_set& b) { return a.length < b.length; });
    EXPECT_LE(longest->length - shortest->length, 1u) << "lengths must differ by at most one";
    for (size_t i = 0; i < s.heap.size(); ++i) {
        const pv_heap_set& h = s.heap[i];
        if (h.length == 0) continue;
        const uint32_t before = h.length - 1 - h.after_middle;
        EXPECT_LE(std::max(before, h.after_middle) - std::min(before, h.after_middle), 1u)
            << "set " << i << " middle link is not at the halfway point";
    }
    for (uint32_t slot = 0; slot < state.max_svos(); ++slot) EXPECT_EQ(s.heads[slot], PV_NONE);
}

INSTANTIATE_TEST_SUITE_P(Shapes, HeapInit,
                         ::testing::Values(Shape{1, 1}, Shape{2, 1}, Shape{7, 3}, Shape{5, 8}, Shape{3, 64},
                                           Shape{1000, 7}, Shape{4096, 128}, Shape{100003, 64},
                                           Shape{65536, 1}),
                         [](const ::testing::TestParamInfo<Shape>& p) {
                             return std::to_string(p.param.capacity) + "_nodes_" +
                                    std::to_string(p.param.sets) + "_sets";
                         });

TEST(HeapInit, DefaultsComeFromTheDevice) {
    VoxelState state(test::runtime(), {.capacity_nodes = 1024});
    EXPECT_EQ(state.heap_sets(), default_heap_sets(test::runtime().device()));
    EXPECT_EQ(state.max_svos(), kDefaultMaxSvos);
    EXPECT_GE(state.heap_sets(), test::runtime().device().compute_units);
}

TEST(HeapInit, CapacityBeyondTheDeviceIsAClearError) {
    const uint32_t huge = 0xFFFFFFFEu;
    ASSERT_LT(test::runtime().device().max_alloc_bytes, uint64_t{huge} * sizeof(pv_node))
        << "this device can hold 192 GiB in one buffer; the test needs a smaller one";
    try {
        VoxelState state(test::runtime(), {.capacity_nodes = huge, .heap_sets = 4});
        FAIL() << "expected an error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("exceeds the device's largest buffer"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace pv
