// The shared structs (node, heap set, journal entry, heap summary, quaternion, stroke) must be
// byte-for-byte the same in OpenCL C and in C++.
#include <cstddef>

#include "polyvox/gpu/heap_summary.h"
#include "polyvox/gpu/journal.h"
#include "polyvox/gpu/stroke.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

constexpr size_t kProbeWords = 55;

TEST(LayoutAgreement, OpenClSeesTheSameBytesAsCpp) {
    cl::Runtime& rt = test::runtime();
    cl::Kernel probe = rt.kernel(test::test_program("layout_probe.cl"), "layout_probe");
    cl::Buffer out = rt.buffer(sizeof(uint32_t) * kProbeWords, "probe output");
    cl::set_args(probe.get(), out);
    rt.run(probe.get(), 1, "layout_probe");
    uint32_t seen[kProbeWords] = {};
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

    // The quaternion is x, y, z, w by name on both sides (docs/conventions.md).
    EXPECT_EQ(seen[28], sizeof(pv_quat));
    EXPECT_EQ(seen[28], 16u);
    EXPECT_EQ(seen[29], offsetof(pv_quat, x));
    EXPECT_EQ(seen[30], offsetof(pv_quat, y));
    EXPECT_EQ(seen[31], offsetof(pv_quat, z));
    EXPECT_EQ(seen[32], offsetof(pv_quat, w));
    EXPECT_EQ(seen[33], sizeof(pv_stroke));
    EXPECT_EQ(seen[33], 256u);
    EXPECT_EQ(seen[34], offsetof(pv_stroke, p0));
    EXPECT_EQ(seen[35], offsetof(pv_stroke, p1));
    EXPECT_EQ(seen[36], offsetof(pv_stroke, extent));
    EXPECT_EQ(seen[37], offsetof(pv_stroke, orientation) + offsetof(pv_quat, x));
    EXPECT_EQ(seen[38], offsetof(pv_stroke, orientation) + offsetof(pv_quat, y));
    EXPECT_EQ(seen[39], offsetof(pv_stroke, orientation) + offsetof(pv_quat, z));
    EXPECT_EQ(seen[40], offsetof(pv_stroke, orientation) + offsetof(pv_quat, w));
    EXPECT_EQ(seen[41], offsetof(pv_stroke, colour));
    EXPECT_EQ(seen[42], offsetof(pv_stroke, params));
    EXPECT_EQ(seen[43], offsetof(pv_stroke, weight));
    EXPECT_EQ(seen[44], offsetof(pv_stroke, speed));
    EXPECT_EQ(seen[45], offsetof(pv_stroke, phase));
    EXPECT_EQ(seen[46], offsetof(pv_stroke, shape));
    EXPECT_EQ(seen[47], offsetof(pv_stroke, root));
    EXPECT_EQ(seen[48], offsetof(pv_stroke, depth));
    EXPECT_EQ(seen[49], offsetof(pv_stroke, axes));
    EXPECT_EQ(seen[50], offsetof(pv_stroke, ab_unit));
    EXPECT_EQ(seen[51], offsetof(pv_stroke, ab_axes));
    EXPECT_EQ(seen[52], offsetof(pv_stroke, bounds_min));
    EXPECT_EQ(seen[53], offsetof(pv_stroke, bounds_max));
    EXPECT_EQ(seen[54], offsetof(pv_stroke, scale));
}

}  // namespace
}  // namespace pv
