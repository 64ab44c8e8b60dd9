// The node and heap-set layout must be byte-for-byte the same in OpenCL C and in C++.
#include <cstddef>

#include "polyvox/gpu/heap_summary.h"
#include "polyvox/gpu/journal.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

TEST(LayoutAgreement, OpenClSeesTheSameBytesAsCpp) {
    cl::Runtime& rt = test::runtime();
    cl::Kernel probe = rt.kernel(test::test_program("layout_probe.cl"), "layout_probe");
    cl::Buffer out = rt.buffer(sizeof(uint32_t) * 28, "probe output");
    cl::set_args(probe.get(), out);
    rt.run(probe.get(), 1, "layout_probe");
    uint32_t seen[28] = {};
    rt.read(out.get(), 0, sizeof seen, seen);

    EXPECT_EQ(seen[0], sizeof(pv_node));
    EXPECT_EQ(seen[0], 48u);
    EXPECT_EQ(seen[1], offsetof(pv_node, meta));
    EXPECT_EQ(seen[2], offsetof(pv_node, surface));
    EXPECT_EQ(seen[3], offsetof(pv_node, attr) + 0);
    EXPECT_EQ(seen[4], offsetof(pv_node, attr) + 4);
    EXPECT_EQ(seen[5], offsetof(pv_node, attr) + 8);
    for (uint32_t c = 0; c < 8; ++c)
        EXPECT_EQ(seen[6 + c], offsetof(pv_node, child) + 4 * c) << "child " << c;
    EXPECT_EQ(seen[14], sizeof(pv_heap_set));
    EXPECT_EQ(seen[15], offsetof(pv_heap_set, head));
    EXPECT_EQ(seen[16], offsetof(pv_heap_set, middle));
    EXPECT_EQ(seen[17], offsetof(pv_heap_set, length));
    EXPECT_EQ(seen[18], offsetof(pv_heap_set, after_middle));
    EXPECT_EQ(seen[19], PV_NONE);
    EXPECT_EQ(seen[20], PV_FORMAT_VERSION);
    EXPECT_EQ(seen[21], sizeof(pv_journal_entry));
    EXPECT_EQ(seen[22], offsetof(pv_journal_entry, node));
    EXPECT_EQ(seen[23], offsetof(pv_journal_entry, before));
    EXPECT_EQ(seen[24], sizeof(pv_heap_summary));
    EXPECT_EQ(seen[25], offsetof(pv_heap_summary, min_length));
    EXPECT_EQ(seen[26], offsetof(pv_heap_summary, max_length));
    EXPECT_EQ(seen[27], offsetof(pv_heap_summary, total));
}

}  // namespace
}  // namespace pv
