// The sculpting tools inflate, buildup, flatten, smooth and move (kernels/tools/*.cl,
// docs/tools.md): seeded random strokes over a sphere, with random values of each tool's declared
// parameters, give the same filled voxels and colours on the device as in the CPU reference; each
// tool keeps the property its rule promises, checked here from the voxels alone (in double, away
// from ties); and the Voxel State is valid after twenty strokes of each.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <utility>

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

    // Both sides: single voxels filled just outside the ball's surface and emptied just inside
    // it, in other colours, for the tools that even a surface out or drag it (smooth, move): a
    // plain ball is already as smooth as smooth makes it.
    void roughen(reference::ReferenceSvo* reference, uint32_t seed) {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> voxel(32 - 20, 32 + 19);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (int n = 0; n < 3000; ++n) {
            const float c[3] = {float(voxel(rng)) + 0.5f, float(voxel(rng)) + 0.5f, float(voxel(rng)) + 0.5f};
            const float r =
                std::sqrt((c[0] - kCentre) * (c[0] - kCentre) + (c[1] - kCentre) * (c[1] - kCentre) +
                          (c[2] - kCentre) * (c[2] - kCentre));
            if (std::abs(r - kRadius) > 1.5f) continue;
            // A dab of diameter 1 on a voxel centre holds that centre alone.
            pv_stroke dab = make_stroke(c[0], c[1], c[2], c[0], c[1], c[2], 1.0f);
            for (int k = 0; k < 3; ++k) dab.colour[k] = unit(rng);
            apply(r > kRadius ? "add" : "remove", dab, reference);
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

// Each of the tool's declared parameters (its @param lines) drawn from its range. Tools without
// any draw nothing, so their random streams are what they were before parameters existed.
void randomise_params(const char* tool, pv_stroke& s, std::mt19937& rng) {
    const ToolInfo info = tool_info(tool);
    for (size_t k = 0; k < info.params.size(); ++k)
        s.params[k] = std::uniform_real_distribution<float>(info.params[k].min, info.params[k].max)(rng);
}

// smooth and move work on a roughened ball (Scene::roughen); the first three on the plain one.
bool is_new_sculpt_tool(const char* tool) {
    return std::string(tool) == "smooth" || std::string(tool) == "move";
}

pv_stroke random_stroke(const char* tool, std::mt19937& rng) {
    pv_stroke s = random_stroke(rng);
    if (is_new_sculpt_tool(tool)) {
        // smooth changes only rough spots and move acts at the segment's end: slide the segment
        // so that its end (move) or its start (smooth) lies on the ball's surface, give or take
        // a voxel.
        float* on = std::string(tool) == "move" ? s.p1 : s.p0;
        const float d[3] = {on[0] - kCentre, on[1] - kCentre, on[2] - kCentre};
        const float len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 1e-6f;
        const float r = kRadius + std::uniform_real_distribution<float>(-1.0f, 1.0f)(rng);
        const float shift[3] = {d[0] * (r / len - 1.0f), d[1] * (r / len - 1.0f), d[2] * (r / len - 1.0f)};
        for (int k = 0; k < 3; ++k) s.p0[k] += shift[k], s.p1[k] += shift[k];
    }
    randomise_params(tool, s, rng);
    return s;
}

std::string describe(const pv_stroke& s) {
    return "p0 (" + std::to_string(s.p0[0]) + ", " + std::to_string(s.p0[1]) + ", " +
           std::to_string(s.p0[2]) + ") p1 (" + std::to_string(s.p1[0]) + ", " + std::to_string(s.p1[1]) +
           ", " + std::to_string(s.p1[2]) + ") extent (" + std::to_string(s.extent[0]) + ", " +
           std::to_string(s.extent[1]) + ", " + std::to_string(s.extent[2]) + ") weight " +
           std::to_string(s.weight) + " params[0] " + std::to_string(s.params[0]);
}

// The stroke as the tool sees it (weight applied as its mode says), for the inside test.
pv_stroke prepared(const char* tool, pv_stroke s) {
    s.root = 0;
    s.depth = kDepth;
    prepare_stroke(s, tool_info(tool).weight_mode);
    return s;
}

// The prepared stroke's tip at its end alone (move's region), as a dab at p1.
pv_stroke end_tip(pv_stroke s) {
    for (int k = 0; k < 4; ++k) {
        s.p0[k] = s.p1[k];
        s.ab_axes[k] = s.ab_unit[k] = 0.0f;
    }
    return s;
}

// smooth's and move's strength at (x, y, z) for a prepared stroke, in double: the weight times
// 1 - falloff r^2, r the distance to the segment's nearest point in the tip's unit-shape space.
double strength_at(const pv_stroke& p, double x, double y, double z) {
    const double d[3] = {x - p.p0[0], y - p.p0[1], z - p.p0[2]};
    double v[3], along = 0.0;
    for (int r = 0; r < 3; ++r) {
        v[r] = double(p.axes[r][0]) * d[0] + double(p.axes[r][1]) * d[1] + double(p.axes[r][2]) * d[2];
        along += v[r] * p.axes[r][3] * p.ab_unit[r];
    }
    const double t = p.ab_unit[3] > 0.0f ? std::clamp(along / p.ab_unit[3], 0.0, 1.0) : 0.0;
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) r2 += std::pow((v[k] - t * p.ab_axes[k]) * p.axes[k][3], 2.0);
    return p.weight * (1.0 - std::clamp(double(p.params[0]), 0.0, 1.0) * std::min(r2, 1.0));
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

// Whether some voxel was filled or emptied (move may keep the count; colours do not count).
bool filled_changed(const std::vector<reference::ReferenceVoxel>& a,
                    const std::vector<reference::ReferenceVoxel>& b) {
    if (a.size() != b.size()) return true;
    for (size_t n = 0; n < a.size(); ++n)
        if (a[n].i != b[n].i || a[n].j != b[n].j || a[n].k != b[n].k) return true;
    return false;
}

using FailFn = std::function<bool(const std::string&, uint32_t, uint32_t, uint32_t)>;

// smooth: outside the tip nothing changes; inside, the binomial 5x5x5 sum S of the old filled
// voxels and the strength a decide (new occupancy o + (S / 4096 - o) a at least 1/2), and a voxel
// left filled has the blended mean colour (within 1 per channel). Near-ties are left out. True
// when fail() says to stop.
bool keeps_smooth_rule(const pv_stroke& p, const VoxelMap& before, const VoxelMap& after,
                       const FailFn& fail) {
    const int w[5] = {1, 4, 6, 4, 1};
    const uint32_t side = 1u << kDepth;
    for (uint32_t i = 0; i < side; ++i)
        for (uint32_t j = 0; j < side; ++j)
            for (uint32_t k = 0; k < side; ++k) {
                const auto was = before.find({i, j, k});
                const auto is = after.find({i, j, k});
                if (!inside(p, i, j, k)) {
                    if ((was == before.end()) != (is == after.end()) ||
                        (is != after.end() && was->second != is->second))
                        if (fail("changed outside the tip", i, j, k)) return true;
                    continue;
                }
                int filled = 0;
                int sum[4] = {0, 0, 0, 0};
                for (int di = -2; di <= 2; ++di)
                    for (int dj = -2; dj <= 2; ++dj)
                        for (int dk = -2; dk <= 2; ++dk) {
                            const auto n =
                                before.find({i + uint32_t(di), j + uint32_t(dj), k + uint32_t(dk)});
                            if (n == before.end()) continue;  // off-grid keys wrap and are never filled
                            const int weight = w[di + 2] * w[dj + 2] * w[dk + 2];
                            filled += weight;
                            for (int c = 0; c < 4; ++c) sum[c] += weight * int((n->second >> (8 * c)) & 0xFF);
                        }
                const double a = strength_at(p, i + 0.5, j + 0.5, k + 0.5);
                const bool had = was != before.end();
                const double margin = had ? 2048.0 - (4096 - filled) * a : filled * a - 2048.0;
                if (std::abs(margin) < 0.5) continue;  // a tie: float and double may differ
                if ((margin > 0.0) != (is != after.end()) &&
                    fail(margin > 0.0 ? "should be filled" : "should be empty", i, j, k))
                    return true;
                if (margin <= 0.0 || is == after.end()) continue;
                for (int c = 0; c < 4; ++c) {
                    const double mean = std::floor((sum[c] + filled / 2) / filled);
                    const double own = had ? double((was->second >> (8 * c)) & 0xFF) : mean;
                    const double want = std::floor(own + (mean - own) * a + 0.5);
                    if (std::abs(want - double((is->second >> (8 * c)) & 0xFF)) > 1.0) {
                        if (fail("colour is not the blended mean", i, j, k)) return true;
                        break;
                    }
                }
            }
    return false;
}

// move: outside the tip at p1 nothing changes; inside, voxel c holds what voxel floor(c - (p1 -
// p0) a) held (empty off the grid). Sources within 1e-3 of a voxel boundary are left out.
bool keeps_move_rule(const pv_stroke& p, const VoxelMap& before, const VoxelMap& after, const FailFn& fail) {
    const pv_stroke end = end_tip(p);
    const uint32_t side = 1u << kDepth;
    const double d[3] = {double(p.p1[0]) - p.p0[0], double(p.p1[1]) - p.p0[1], double(p.p1[2]) - p.p0[2]};
    for (uint32_t i = 0; i < side; ++i)
        for (uint32_t j = 0; j < side; ++j)
            for (uint32_t k = 0; k < side; ++k) {
                const auto is = after.find({i, j, k});
                std::optional<uint32_t> want;
                if (!inside(end, i, j, k)) {
                    if (const auto was = before.find({i, j, k}); was != before.end()) want = was->second;
                } else {
                    const double a = strength_at(end, i + 0.5, j + 0.5, k + 0.5);
                    const double c[3] = {i + 0.5, j + 0.5, k + 0.5};
                    int64_t q[3];
                    bool tie = false, off_grid = false;
                    for (int n = 0; n < 3; ++n) {
                        const double x = c[n] - d[n] * a;
                        tie = tie || std::abs(x - std::round(x)) < 1e-3;
                        q[n] = int64_t(std::floor(x));
                        off_grid = off_grid || q[n] < 0 || q[n] >= int64_t(side);
                    }
                    if (tie) continue;
                    if (!off_grid)
                        if (const auto from = before.find({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])});
                            from != before.end())
                            want = from->second;
                }
                const std::optional<uint32_t> got =
                    is == after.end() ? std::nullopt : std::optional<uint32_t>(is->second);
                if (got != want &&
                    fail(want ? "should hold its source's material" : "should be empty", i, j, k))
                    return true;
            }
    return false;
}

class SculptTool : public ::testing::TestWithParam<std::tuple<const char*, uint32_t>> {};

TEST_P(SculptTool, DeviceMatchesTheCpuReference) {
    const auto [tool, seed] = GetParam();
    std::mt19937 rng(seed);
    Scene scene;
    reference::ReferenceSvo reference(kDepth);
    scene.make_ball(&reference);
    if (is_new_sculpt_tool(tool)) scene.roughen(&reference, seed + 500u);
    size_t changed_steps = 0;  // the strokes must do something, or the comparison proves little
    // move only drags where its end tip crosses a surface and a smooth stroke only changes rough
    // spots: give them more strokes for the same three that change something.
    const int steps = is_new_sculpt_tool(tool) ? 12 : 8;
    for (int step = 0; step < steps; ++step) {
        const pv_stroke s = random_stroke(tool, rng);
        SCOPED_TRACE(::testing::Message()
                     << tool << " seed " << seed << " step " << step << " " << describe(s));
        const std::vector<reference::ReferenceVoxel> before = reference.sorted_voxels();
        scene.apply(tool, s, &reference);
        const VoxelMap device = scene.voxels();
        ASSERT_EQ(device.size(), reference.size());
        if (filled_changed(before, reference.sorted_voxels())) ++changed_steps;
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
    EXPECT_GE(changed_steps, 3u) << "too few of the strokes filled or emptied a voxel";
}

// Inflate and buildup: nothing filled changes, and exactly the empty voxels inside the tip that
// touch the old material by a face are added (buildup at full weight in the brush colour).
TEST_P(SculptTool, KeepsItsRule) {
    const auto [tool, seed] = GetParam();
    std::mt19937 rng(seed + 1000u);
    Scene scene;
    scene.make_ball(nullptr);
    if (is_new_sculpt_tool(tool)) scene.roughen(nullptr, seed + 1500u);
    for (int step = 0; step < 6; ++step) {
        const pv_stroke s = random_stroke(tool, rng);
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
        if (std::string(tool) == "smooth") {
            if (keeps_smooth_rule(p, before, after, fail)) return;
            continue;
        }
        if (std::string(tool) == "move") {
            if (keeps_move_rule(p, before, after, fail)) return;
            continue;
        }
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
    if (is_new_sculpt_tool(tool)) scene.roughen(nullptr, seed + 2500u);
    for (int step = 0; step < 20; ++step) {
        const pv_stroke s = random_stroke(tool, rng);
        SCOPED_TRACE(::testing::Message() << tool << " step " << step << " " << describe(s));
        scene.apply(tool, s, nullptr);
        PV_EXPECT_VALID(scene.state);
    }
}

INSTANTIATE_TEST_SUITE_P(Tools, SculptTool,
                         ::testing::Combine(::testing::Values("inflate", "buildup", "flatten", "smooth",
                                                              "move"),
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

// Worked by hand: a 3^3 block at x 10..12 (a box dab of width 3 at x = 11.5); an axis-aligned box
// tip 16 wide at p1 = (16, 16, 16) holds voxels 8..23 on each axis, and at weight 1 and falloff 0
// each takes the voxel p1 - p0 = 4 behind it in x, so the block lands at x 14..16 in its colour
// and nothing else is filled. At weight 1/2 it moves 2. A dab (p0 == p1) changes nothing.
TEST(SculptTool, MoveDisplacesADabByTheSegment) {
    Scene scene;
    pv_stroke block = make_stroke(11.5f, 16.5f, 16.5f, 11.5f, 16.5f, 16.5f, 3.0f);
    block.shape = PV_TIP_BOX;
    block.colour[0] = 0.0f, block.colour[1] = 0.5f;
    scene.apply("add", block, nullptr);
    const VoxelMap placed = scene.voxels();
    ASSERT_EQ(placed.size(), 27u);
    const uint32_t colour = placed.begin()->second;
    const auto block_at = [&](uint32_t x0) {
        VoxelMap m;
        for (uint32_t i = x0; i < x0 + 3; ++i)
            for (uint32_t j = 15; j <= 17; ++j)
                for (uint32_t k = 15; k <= 17; ++k) m[{i, j, k}] = colour;
        return m;
    };
    ASSERT_EQ(placed, block_at(10));

    pv_stroke drag = make_stroke(12, 16, 16, 16, 16, 16, 16.0f);
    drag.shape = PV_TIP_BOX;
    drag.params[0] = 0.0f;  // no falloff: everything under the tip moves alike
    ASSERT_EQ(scene.executer.apply(scene.svo, "move", drag).status, SegmentStatus::kApplied);
    EXPECT_EQ(scene.voxels(), block_at(14));
    PV_EXPECT_VALID(scene.state);

    drag.weight = 0.5f;
    scene.apply("move", drag, nullptr);
    EXPECT_EQ(scene.voxels(), block_at(16));

    const StrokeStats dab =
        scene.executer.apply(scene.svo, "move", make_stroke(16, 16, 16, 16, 16, 16, 16.0f));
    EXPECT_EQ(dab.status, SegmentStatus::kUnchanged);
    EXPECT_EQ(scene.voxels(), block_at(16));
    PV_EXPECT_VALID(scene.state);
}

// The executer passes the params as the caller gives them: smooth with falloff 1 spares a lone
// voxel 3/4 of the way to the rim (strength 1 - 0.5625) that falloff 0 removes (reference_tools_test
// works the numbers).
TEST(SculptTool, SmoothUsesTheFalloffItIsGiven) {
    for (const float falloff : {1.0f, 0.0f}) {
        Scene scene;
        scene.apply("add", make_stroke(10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 0.5f), nullptr);
        ASSERT_EQ(scene.voxels().size(), 1u);
        pv_stroke s = make_stroke(13.5f, 10.5f, 10.5f, 13.5f, 10.5f, 10.5f, 8.0f);
        s.params[0] = falloff;
        scene.apply("smooth", s, nullptr);
        EXPECT_EQ(scene.voxels().size(), falloff == 1.0f ? 1u : 0u) << "falloff " << falloff;
        PV_EXPECT_VALID(scene.state);
    }
}

}  // namespace
}  // namespace pv
