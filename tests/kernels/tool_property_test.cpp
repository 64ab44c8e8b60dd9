// Property test: seeded random sequences of strokes give the same filled leaf voxels on the device
// as in the CPU reference, with the same colours; the validator is clean after every stroke.
#include <random>

#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/reference_tools.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

constexpr uint32_t kDepth = 6;  // 64^3: big enough for every case, small enough for the reference

pv_stroke random_stroke(std::mt19937& rng) {
    std::uniform_real_distribution<float> pos(-8.0f, 72.0f);  // partly outside the grid
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    pv_stroke s = make_stroke(pos(rng), pos(rng), pos(rng), 0, 0, 0, 1);
    const float reach = unit(rng) < 0.3f ? 0.0f : 12.0f * unit(rng);  // 30 % dabs
    for (int k = 0; k < 3; ++k) s.p1[k] = s.p0[k] + reach * gauss(rng);
    // Sizes from sub-voxel to a quarter of the grid, not always round.
    const float base = unit(rng) < 0.15f ? 0.4f + 0.6f * unit(rng) : 1.0f + 15.0f * unit(rng);
    for (int k = 0; k < 3; ++k) s.extent[k] = base * (0.5f + unit(rng));
    float q[4] = {gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
    const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    s.orientation = pv_quat{q[0] / n, q[1] / n, q[2] / n, q[3] / n};
    s.shape = unit(rng) < 0.3f ? PV_TIP_BOX : PV_TIP_ELLIPSOID;
    for (int k = 0; k < 3; ++k) s.colour[k] = unit(rng);
    s.weight = unit(rng) < 0.5f ? 1.0f : 0.2f + 0.8f * unit(rng);
    return s;
}

const char* random_tool(std::mt19937& rng, int step) {
    if (step < 3) return "add";  // give the other tools something to work on
    const int r = static_cast<int>(rng() % 10);
    return r < 4 ? "add" : r < 6 ? "remove" : r < 8 ? "paint" : r < 9 ? "smooth" : "move";
}

class ToolProperty : public ::testing::TestWithParam<uint32_t> {};

TEST_P(ToolProperty, DeviceMatchesTheCpuReference) {
    std::mt19937 rng(GetParam());
    VoxelState state(test::runtime(), {.capacity_nodes = 1u << 19, .heap_sets = 64, .max_svos = 1});
    ToolExecuter executer(state);
    const SvoId svo = state.create_svo(kDepth);
    reference::ReferenceSvo reference(kDepth);

    for (int step = 0; step < 24; ++step) {
        const char* tool = random_tool(rng, step);
        pv_stroke s = random_stroke(rng);
        if (std::string(tool) == "smooth")  // keep the 125-neighbour tool's work small
            for (int k = 0; k < 3; ++k) s.extent[k] = std::min(s.extent[k], 8.0f);
        // Each declared parameter (smooth's and move's falloff) anywhere in its range.
        const ToolInfo info = tool_info(tool);
        for (size_t k = 0; k < info.params.size(); ++k)
            s.params[k] = std::uniform_real_distribution<float>(info.params[k].min, info.params[k].max)(rng);
        SCOPED_TRACE(::testing::Message()
                     << "seed " << GetParam() << " step " << step << " tool " << tool << " p0 (" << s.p0[0]
                     << ", " << s.p0[1] << ", " << s.p0[2] << ") extent (" << s.extent[0] << ", "
                     << s.extent[1] << ", " << s.extent[2] << ")");
        executer.apply(svo, tool, s);
        reference.apply(tool, s);

        const VoxelStateSnapshot snap = state.snapshot();
        const ValidationReport report = validate(snap);
        ASSERT_TRUE(report.ok()) << report.to_string();
        ASSERT_EQ(report.used_nodes + report.free_nodes, state.capacity());

        const std::vector<LeafVoxel> device = leaf_voxels(snap, state.root(svo), kDepth);
        ASSERT_EQ(device.size(), reference.voxels().size());
        size_t mismatched = 0;
        for (const LeafVoxel& v : device) {
            const auto found = reference.voxels().find(reference::VoxelKey{v.i, v.j, v.k});
            if (found == reference.voxels().end()) {
                ADD_FAILURE() << "voxel " << v.i << "," << v.j << "," << v.k
                              << " is filled on the device only";
                if (++mismatched > 5) return;
                continue;
            }
            for (int k = 0; k < 4; ++k) {
                const int a = int((v.rgba >> (8 * k)) & 0xFF),
                          b = int((found->second.rgba >> (8 * k)) & 0xFF);
                if (std::abs(a - b) > 1) {
                    ADD_FAILURE() << "voxel " << v.i << "," << v.j << "," << v.k << " colour " << std::hex
                                  << v.rgba << " vs reference " << found->second.rgba;
                    if (++mismatched > 5) return;
                    break;
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, ToolProperty, ::testing::Values(1u, 2u, 3u, 2026u));

}  // namespace
}  // namespace pv
