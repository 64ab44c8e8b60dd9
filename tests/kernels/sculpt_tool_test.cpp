// The sculpting tools inflate, buildup and flatten (kernels/tools/*.cl, docs/tools.md): seeded random
// strokes over a sphere give the same filled voxels and colours on the device as in the CPU
// reference; each tool keeps the property its rule promises, checked here from the voxels alone;
// and the Voxel State is valid after twenty strokes of each.
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "polyvox/gpu/surface.h"
#include "polyvox/gpu/swept_tip.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/reference_tools.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

constexpr uint32_t kDepth = 6;  // 64^3
constexpr float kCentre = 32.0f;
constexpr float kRadius = 18.0f;
const int kFaces[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;
using VoxelMap = std::map<Key, uint32_t>;  // filled voxel -> RGBA8

struct Scene {
    Scene()
        : state(test::runtime(), {.capacity_nodes = 1u << 19, .heap_sets = 64, .max_svos = 1}),
          executer(state),
          svo(state.create_svo(kDepth)) {}

    // Both sides: a sphere and three patches of other colours, so neighbour means vary.
    void make_ball(reference::ReferenceSvo* reference) {
        pv_stroke ball = make_stroke(kCentre, kCentre, kCentre, kCentre, kCentre, kCentre, 2.0f * kRadius);
        ball.colour[0] = 0.2f, ball.colour[1] = 0.4f, ball.colour[2] = 0.9f;
        apply("add", ball, reference);
        const float patches[3][3] = {{32, 32, 50}, {50, 32, 32}, {20, 20, 20}};
        for (int n = 0; n < 3; ++n) {
            pv_stroke patch = make_stroke(patches[n][0], patches[n][1], patches[n][2], patches[n][0] + 4.0f,
                                          patches[n][1], patches[n][2], 10.0f);
            patch.colour[0] = 0.9f, patch.colour[1] = 0.3f * float(n), patch.colour[2] = 0.1f;
            apply("add", patch, reference);
        }
    }

    void apply(const char* tool, const pv_stroke& s, reference::ReferenceSvo* reference) {
        // kUnchanged is fine: a tip that touches no material grows nothing.
        ASSERT_NE(executer.apply(svo, tool, s).status, SegmentStatus::kNeedMemory);
        if (reference) reference->apply(tool, s);
    }

    VoxelMap voxels() const {
        VoxelMap out;
        for (const LeafVoxel& v : leaf_voxels(state.snapshot(), state.root(svo), kDepth))
            out[{v.i, v.j, v.k}] = v.rgba;
        return out;
    }

    VoxelState state;
    ToolExecuter executer;
    SvoId svo;
};

// A stroke that starts near the ball's surface, of any orientation, shape and size up to a
// quarter of the ball (the neighbourhood tools descend to every leaf of the tip).
pv_stroke random_stroke(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    float dir[3] = {gauss(rng), gauss(rng), gauss(rng)};
    const float len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]) + 1e-6f;
    const float r = kRadius * (0.8f + 0.4f * unit(rng));
    pv_stroke s = make_stroke(kCentre + r * dir[0] / len, kCentre + r * dir[1] / len,
                              kCentre + r * dir[2] / len, 0, 0, 0, 1);
    const float reach = unit(rng) < 0.3f ? 0.0f : 8.0f * unit(rng);  // 30 % dabs
    for (int k = 0; k < 3; ++k) s.p1[k] = s.p0[k] + reach * gauss(rng);
    const float base = unit(rng) < 0.15f ? 0.4f + 0.6f * unit(rng) : 2.0f + 8.0f * unit(rng);
    for (int k = 0; k < 3; ++k) s.extent[k] = base * (0.5f + unit(rng));
    float q[4] = {gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
    const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    s.orientation = pv_quat{q[0] / n, q[1] / n, q[2] / n, q[3] / n};
    s.shape = unit(rng) < 0.3f ? PV_TIP_BOX : PV_TIP_ELLIPSOID;
    for (int k = 0; k < 3; ++k) s.colour[k] = unit(rng);
    s.weight = unit(rng) < 0.5f ? 1.0f : 0.2f + 0.8f * unit(rng);
    return s;
}

std::string describe(const pv_stroke& s) {
    return "p0 (" + std::to_string(s.p0[0]) + ", " + std::to_string(s.p0[1]) + ", " +
           std::to_string(s.p0[2]) + ") p1 (" + std::to_string(s.p1[0]) + ", " + std::to_string(s.p1[1]) +
           ", " + std::to_string(s.p1[2]) + ") extent (" + std::to_string(s.extent[0]) + ", " +
           std::to_string(s.extent[1]) + ", " + std::to_string(s.extent[2]) + ") weight " +
           std::to_string(s.weight);
}

// The stroke as the tool sees it (weight applied as its mode says), for the inside test.
pv_stroke prepared(const char* tool, pv_stroke s) {
    s.root = 0;
    s.depth = kDepth;
    prepare_stroke(s, std::string(tool) == "buildup" ? WeightMode::kStrength : WeightMode::kScalesTip);
    return s;
}

bool inside(const pv_stroke& prepared_stroke, uint32_t i, uint32_t j, uint32_t k) {
    return pv_swept_contains(&prepared_stroke, float(i) + 0.5f, float(j) + 0.5f, float(k) + 0.5f);
}

bool has_face_neighbour(const VoxelMap& m, uint32_t i, uint32_t j, uint32_t k) {
    for (const auto& f : kFaces)
        if (m.count({i + uint32_t(f[0]), j + uint32_t(f[1]), k + uint32_t(f[2])}))
            return true;  // wraps off-grid
    return false;
}

class SculptTool : public ::testing::TestWithParam<std::tuple<const char*, uint32_t>> {};

TEST_P(SculptTool, DeviceMatchesTheCpuReference) {
    const auto [tool, seed] = GetParam();
    std::mt19937 rng(seed);
    Scene scene;
    reference::ReferenceSvo reference(kDepth);
    scene.make_ball(&reference);
    size_t changed_steps = 0;  // the strokes must do something, or the comparison proves little
    for (int step = 0; step < 8; ++step) {
        const pv_stroke s = random_stroke(rng);
        SCOPED_TRACE(::testing::Message()
                     << tool << " seed " << seed << " step " << step << " " << describe(s));
        const size_t before = reference.size();
        scene.apply(tool, s, &reference);
        const VoxelMap device = scene.voxels();
        ASSERT_EQ(device.size(), reference.size());
        if (reference.size() != before) ++changed_steps;
        int mismatched = 0;
        for (const auto& [key, rgba] : device) {
            const auto [i, j, k] = key;
            const std::optional<uint32_t> want = reference.get(i, j, k);
            bool same = want.has_value();
            for (int c = 0; same && c < 4; ++c)
                same = std::abs(int((rgba >> (8 * c)) & 0xFF) - int((*want >> (8 * c)) & 0xFF)) <= 1;
            if (!same) {
                ADD_FAILURE() << "voxel " << i << "," << j << "," << k << " device " << std::hex << rgba
                              << (want ? " reference " : " not in the reference ") << (want ? *want : 0u);
                if (++mismatched > 5) return;
            }
        }
    }
    EXPECT_GE(changed_steps, 3u) << "too few of the strokes changed the voxel count";
}

// Inflate and buildup: nothing filled changes, and exactly the empty voxels inside the tip that
// touch the old material by a face are added (buildup at full weight in the brush colour).
TEST_P(SculptTool, KeepsItsRule) {
    const auto [tool, seed] = GetParam();
    std::mt19937 rng(seed + 1000u);
    Scene scene;
    scene.make_ball(nullptr);
    for (int step = 0; step < 6; ++step) {
        const pv_stroke s = random_stroke(rng);
        SCOPED_TRACE(::testing::Message()
                     << tool << " seed " << seed << " step " << step << " " << describe(s));
        const VoxelMap before = scene.voxels();
        scene.apply(tool, s, nullptr);
        const VoxelMap after = scene.voxels();
        const pv_stroke p = prepared(tool, s);
        const float* n = p.axes[2];  // flatten's plane normal: the tip's z axis
        int bad = 0;
        auto fail = [&](const std::string& what, uint32_t i, uint32_t j, uint32_t k) {
            ADD_FAILURE() << "voxel " << i << "," << j << "," << k << ": " << what;
            return ++bad > 5;
        };
        if (std::string(tool) == "flatten") {
            const uint32_t side = 1u << kDepth;
            for (uint32_t i = 0; i < side; ++i)
                for (uint32_t j = 0; j < side; ++j)
                    for (uint32_t k = 0; k < side; ++k) {
                        const bool was = before.count({i, j, k}) != 0, is = after.count({i, j, k}) != 0;
                        if (!inside(p, i, j, k)) {
                            if (was != is || (is && before.at({i, j, k}) != after.at({i, j, k})))
                                if (fail("changed outside the tip", i, j, k)) return;
                            continue;
                        }
                        // Height above the plane through p1, in double: ties within 1e-3 are left out.
                        const double d = (double(i) + 0.5 - p.p1[0]) * n[0] +
                                         (double(j) + 0.5 - p.p1[1]) * n[1] +
                                         (double(k) + 0.5 - p.p1[2]) * n[2];
                        if (d > 1e-3 && is && fail("filled above the plane", i, j, k)) return;
                        if (d < -1e-3 && !is && fail("empty below the plane", i, j, k)) return;
                        if (was && is && before.at({i, j, k}) != after.at({i, j, k}) &&
                            fail("recoloured, not just kept", i, j, k))
                            return;
                    }
            continue;
        }
        for (const auto& [key, rgba] : before) {
            const auto it = after.find(key);
            if (it == after.end() || it->second != rgba)
                if (fail("filled before and removed or recoloured", std::get<0>(key), std::get<1>(key),
                         std::get<2>(key)))
                    return;
        }
        for (const auto& [key, rgba] : after) {
            if (before.count(key)) continue;
            const auto [i, j, k] = key;
            if (!inside(p, i, j, k) && fail("added outside the tip", i, j, k)) return;
            if (!has_face_neighbour(before, i, j, k) && fail("added away from the old surface", i, j, k))
                return;
            if (std::string(tool) == "buildup" && p.weight == 1.0f && rgba != pv_pack_rgba8(p.colour) &&
                fail("not in the brush colour at full weight", i, j, k))
                return;
        }
        // Nothing the rule adds was left out: every empty voxel inside that touches the material.
        for (const auto& [key, rgba] : before) {
            for (const auto& f : kFaces) {
                const uint32_t i = std::get<0>(key) + uint32_t(f[0]), j = std::get<1>(key) + uint32_t(f[1]),
                               k = std::get<2>(key) + uint32_t(f[2]);
                if (i >= (1u << kDepth) || j >= (1u << kDepth) || k >= (1u << kDepth)) continue;
                if (!before.count({i, j, k}) && inside(p, i, j, k) && !after.count({i, j, k}) &&
                    fail("touches the material inside the tip but was not added", i, j, k))
                    return;
            }
        }
    }
}

TEST_P(SculptTool, TwentyStrokesLeaveAValidState) {
    const auto [tool, seed] = GetParam();
    std::mt19937 rng(seed + 2000u);
    Scene scene;
    scene.make_ball(nullptr);
    for (int step = 0; step < 20; ++step) {
        const pv_stroke s = random_stroke(rng);
        SCOPED_TRACE(::testing::Message() << tool << " step " << step << " " << describe(s));
        scene.apply(tool, s, nullptr);
        PV_EXPECT_VALID(scene.state);
    }
}

INSTANTIATE_TEST_SUITE_P(Tools, SculptTool,
                         ::testing::Combine(::testing::Values("inflate", "buildup", "flatten"),
                                            ::testing::Values(1u, 2u, 3u)),
                         [](const auto& param_info) {
                             return std::string(std::get<0>(param_info.param)) + "_seed" +
                                    std::to_string(std::get<1>(param_info.param));
                         });

// Worked by hand: one voxel, inflated by a dab around it, gains its six face neighbours in its
// colour; at weight 0.2 the tip (radius 0.8 voxels) reaches none of them.
TEST(SculptTool, InflateGrowsOneVoxelIntoItsSixFaceNeighbours) {
    Scene scene;
    pv_stroke seed = make_stroke(10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 0.5f);
    seed.colour[0] = 0.0f, seed.colour[1] = 0.5f;
    scene.apply("add", seed, nullptr);
    const VoxelMap one = scene.voxels();
    ASSERT_EQ(one.size(), 1u);
    const uint32_t colour = one.begin()->second;

    pv_stroke light = make_stroke(10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 8.0f);
    light.weight = 0.2f;
    scene.apply("inflate", light, nullptr);
    EXPECT_EQ(scene.voxels(), one);

    scene.apply("inflate", make_stroke(10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 8.0f), nullptr);
    VoxelMap want = one;
    for (const auto& f : kFaces) want[{10u + f[0], 10u + f[1], 10u + f[2]}] = colour;
    EXPECT_EQ(scene.voxels(), want);
    PV_EXPECT_VALID(scene.state);
}

// Worked by hand: an axis-aligned box tip 16 voxels wide centred at (32, 32, 48), across the
// ball's top (z = 50), covers voxels 24..39 in x and y and 40..55 in z; the plane is z = 48, so
// layers 48..55 empty and layers 40..47 fill (the ball keeps its colours, the corners it did not
// reach take the brush colour), and nothing outside the box changes.
TEST(SculptTool, FlattenCutsAnAxisAlignedBoxToItsPlane) {
    Scene scene;
    scene.make_ball(nullptr);
    const VoxelMap before = scene.voxels();
    pv_stroke s = make_stroke(32.0f, 32.0f, 48.0f, 32.0f, 32.0f, 48.0f, 16.0f);
    s.shape = PV_TIP_BOX;
    s.colour[0] = 1.0f, s.colour[1] = 0.0f, s.colour[2] = 0.0f;
    scene.apply("flatten", s, nullptr);
    const VoxelMap after = scene.voxels();
    VoxelMap want;
    for (const auto& [key, rgba] : before) {
        const auto [i, j, k] = key;
        if (i < 24 || i > 39 || j < 24 || j > 39 || k < 40 || k > 55) want[key] = rgba;
    }
    for (uint32_t i = 24; i <= 39; ++i)
        for (uint32_t j = 24; j <= 39; ++j)
            for (uint32_t k = 40; k <= 47; ++k) {
                const auto it = before.find({i, j, k});
                want[{i, j, k}] = it != before.end() ? it->second : 0xFF0000FFu;  // red, opaque
            }
    EXPECT_EQ(after.size(), want.size());
    EXPECT_TRUE(after == want) << "the flattened voxels differ from the hand-made set";
    PV_EXPECT_VALID(scene.state);
}

}  // namespace
}  // namespace pv
