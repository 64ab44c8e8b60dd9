// The Tool Executer's edge cases, structure (collapse, no creation by paint) and bad input.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "polyvox/gpu/surface.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

struct Fixture {
    explicit Fixture(uint32_t depth, uint32_t capacity = 1u << 18, uint32_t sets = 32)
        : state(test::runtime(), {.capacity_nodes = capacity, .heap_sets = sets, .max_svos = 2}),
          executer(state),
          svo(state.create_svo(depth)),
          depth_(depth) {}

    std::vector<LeafVoxel> voxels() const { return leaf_voxels(state.snapshot(), state.root(svo), depth_); }
    uint64_t tree_nodes() const { return count_tree_nodes(state.snapshot(), state.root(svo)); }

    VoxelState state;
    ToolExecuter executer;
    SvoId svo;
    uint32_t depth_;
};

// Leaf voxels whose centres lie within `radius` of (cx, cy, cz): what a sphere dab must fill.
size_t count_sphere(uint32_t depth, float cx, float cy, float cz, float radius) {
    size_t n = 0;
    const int side = 1 << depth;
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                const float dx = float(i) + 0.5f - cx, dy = float(j) + 0.5f - cy, dz = float(k) + 0.5f - cz;
                // Same arithmetic as the tip test: squared distance in tip space <= 1.
                const float inv = 1.0f / radius;
                const float ux = dx * inv, uy = dy * inv, uz = dz * inv;
                if (ux * ux + uy * uy + uz * uz <= 1.0f) ++n;
            }
    return n;
}

TEST(ToolExecuter, AddADabFillsExactlyTheVoxelsInsideTheSphere) {
    Fixture f(6);
    const StrokeStats stats =
        f.executer.apply(f.svo, "add", make_stroke(30.2f, 31.7f, 29.9f, 30.2f, 31.7f, 29.9f, 14.0f));
    EXPECT_TRUE(stats.changed);
    PV_EXPECT_VALID(f.state);
    const auto voxels = f.voxels();
    EXPECT_EQ(voxels.size(), count_sphere(6, 30.2f, 31.7f, 29.9f, 7.0f));
    for (const LeafVoxel& v : voxels) {
        const float dx = float(v.i) + 0.5f - 30.2f, dy = float(v.j) + 0.5f - 31.7f,
                    dz = float(v.k) + 0.5f - 29.9f;
        ASSERT_LE(std::sqrt(dx * dx + dy * dy + dz * dz), 7.0f + 1e-4f);
        EXPECT_EQ(v.rgba, 0xFFFFFFFFu);
    }
}

TEST(ToolExecuter, SurfaceNormalsOfASphereFaceOutward) {
    Fixture f(7);
    const float c = 64.0f, r = 20.0f;
    f.executer.apply(f.svo, "add", make_stroke(c, c, c, c, c, c, 2 * r));
    int surface_voxels = 0;
    for (const LeafVoxel& v : f.voxels()) {
        float n[3], offset;
        if (!pv_surface_decode(v.surface, n, &offset)) continue;
        ++surface_voxels;
        const float dx = float(v.i) + 0.5f - c, dy = float(v.j) + 0.5f - c, dz = float(v.k) + 0.5f - c;
        const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
        EXPECT_GT((n[0] * dx + n[1] * dy + n[2] * dz) / len, 0.99f) << v.i << "," << v.j << "," << v.k;
        EXPECT_NEAR(offset, r - len, 0.05f);
    }
    EXPECT_GT(surface_voxels, 1000);  // the shell of a radius-20 sphere, roughly 4 pi r^2
}

TEST(ToolExecuter, AGridAlignedCubeCollapsesToAHandfulOfNodes) {
    Fixture f(10);
    pv_stroke box = make_stroke(96, 96, 96, 96, 96, 96, 64.0f);
    box.shape = PV_TIP_BOX;
    box.colour[0] = 1.0f, box.colour[1] = 0.5f, box.colour[2] = 0.25f;
    f.executer.apply(f.svo, "add", box);
    PV_EXPECT_VALID(f.state);
    const auto voxels = f.voxels();
    EXPECT_EQ(voxels.size(), 64u * 64u * 64u);
    EXPECT_LE(f.tree_nodes(), 16u) << "a 64^3 block at depth 10 is one node at level 4 and its path";
    EXPECT_EQ(voxels.front().i, 64u);
    EXPECT_EQ(voxels.back().i, 127u);
}

TEST(ToolExecuter, ASegmentOutsideTheGridChangesNothing) {
    Fixture f(6);
    f.executer.apply(f.svo, "add", make_stroke(10, 10, 10, 12, 10, 10, 6));
    const VoxelStateSnapshot before = f.state.snapshot();
    const StrokeStats stats = f.executer.apply(f.svo, "add", make_stroke(-40, 5, 5, -20, 5, 5, 6));
    EXPECT_FALSE(stats.changed);
    const VoxelStateSnapshot after = f.state.snapshot();
    EXPECT_EQ(0, std::memcmp(before.nodes.data(), after.nodes.data(), before.nodes.size() * sizeof(pv_node)));
}

TEST(ToolExecuter, ATipSmallerThanAVoxelFillsOnlyTheCentreItCovers) {
    Fixture f(5);
    f.executer.apply(f.svo, "add", make_stroke(3.5f, 4.5f, 5.5f, 3.5f, 4.5f, 5.5f, 0.3f));
    auto voxels = f.voxels();
    ASSERT_EQ(voxels.size(), 1u);
    EXPECT_EQ(voxels[0].i, 3u);
    EXPECT_EQ(voxels[0].j, 4u);
    EXPECT_EQ(voxels[0].k, 5u);
    // At a voxel corner, a sub-voxel tip reaches no centre at all.
    f.executer.apply(f.svo, "add", make_stroke(10, 10, 10, 10, 10, 10, 0.3f));
    EXPECT_EQ(f.voxels().size(), 1u);
    PV_EXPECT_VALID(f.state);
}

TEST(ToolExecuter, ATipLargerThanTheGridFillsItAsOneNode) {
    Fixture f(5);
    f.executer.apply(f.svo, "add", make_stroke(16, 16, 16, 16, 16, 16, 500));
    EXPECT_EQ(f.voxels().size(), 32u * 32u * 32u);
    EXPECT_EQ(f.tree_nodes(), 1u);
    f.executer.apply(f.svo, "remove", make_stroke(16, 16, 16, 16, 16, 16, 500));
    EXPECT_EQ(f.voxels().size(), 0u);
    EXPECT_EQ(f.tree_nodes(), 1u);
    PV_EXPECT_VALID(f.state);
    EXPECT_EQ(f.state.free_nodes(), f.state.capacity() - 1);
}

TEST(ToolExecuter, WorksAtTheMaximumDepth) {
    Fixture f(PV_MAX_DEPTH);
    const float far = float((1u << PV_MAX_DEPTH) - 1) + 0.5f;
    f.executer.apply(f.svo, "add", make_stroke(far, far, 0.5f, far, far, 0.5f, 0.5f));
    const auto voxels = f.voxels();
    ASSERT_EQ(voxels.size(), 1u);
    EXPECT_EQ(voxels[0].i, (1u << PV_MAX_DEPTH) - 1);
    EXPECT_EQ(voxels[0].k, 0u);
    EXPECT_EQ(f.tree_nodes(), PV_MAX_DEPTH + 1u);
    PV_EXPECT_VALID(f.state);
}

TEST(ToolExecuter, RemoveExposesNormalsFacingOutOfTheMaterial) {
    Fixture f(6);
    pv_stroke block = make_stroke(32, 32, 32, 32, 32, 32, 40);
    block.shape = PV_TIP_BOX;
    f.executer.apply(f.svo, "add", block);
    f.executer.apply(f.svo, "remove", make_stroke(32, 32, 52, 32, 32, 52, 16));  // a dent in the top face
    PV_EXPECT_VALID(f.state);
    int checked = 0;
    for (const LeafVoxel& v : f.voxels()) {
        const float dx = float(v.i) + 0.5f - 32, dy = float(v.j) + 0.5f - 32, dz = float(v.k) + 0.5f - 52;
        const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (len > 9.0f || len < 8.0f || dz > -1.0f) continue;  // the floor of the dent
        float n[3], offset;
        ASSERT_TRUE(pv_surface_decode(v.surface, n, &offset)) << "exposed voxel without a surface";
        EXPECT_LT((n[0] * dx + n[1] * dy + n[2] * dz) / len, -0.9f) << "normal must point into the dent";
        ++checked;
    }
    EXPECT_GT(checked, 20);
}

TEST(ToolExecuter, PaintRecoloursButNeverCreates) {
    Fixture f(6);
    const StrokeStats nothing = f.executer.apply(f.svo, "paint", make_stroke(20, 20, 20, 40, 20, 20, 10));
    EXPECT_FALSE(nothing.changed);
    EXPECT_EQ(f.tree_nodes(), 1u);
    EXPECT_EQ(f.voxels().size(), 0u);

    f.executer.apply(f.svo, "add", make_stroke(20, 20, 20, 20, 20, 20, 12));
    pv_stroke red = make_stroke(26, 20, 20, 26, 20, 20, 8);
    red.colour[1] = red.colour[2] = 0.0f;
    red.weight = 0.5f;
    const size_t before = f.voxels().size();
    f.executer.apply(f.svo, "paint", red);
    const auto after = f.voxels();
    EXPECT_EQ(after.size(), before);
    int blended = 0;
    for (const LeafVoxel& v : after)
        if (v.rgba != 0xFFFFFFFFu) {
            EXPECT_EQ(v.rgba, pv_blend_rgba8(0xFFFFFFFFu, 0xFF0000FFu, 0.5f));
            ++blended;
        }
    EXPECT_GT(blended, 0);
    PV_EXPECT_VALID(f.state);
}

TEST(ToolExecuter, BadStrokesAreRefusedAndChangeNothing) {
    Fixture f(6);
    f.executer.apply(f.svo, "add", make_stroke(10, 10, 10, 12, 10, 10, 6));
    const VoxelStateSnapshot before = f.state.snapshot();
    auto expect_refused = [&](pv_stroke s, const char* phrase) {
        try {
            f.executer.apply(f.svo, "add", s);
            ADD_FAILURE() << "accepted a stroke that should be refused: " << phrase;
        } catch (const StrokeError& e) {
            EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
        }
    };
    pv_stroke s = make_stroke(10, 10, 10, 12, 10, 10, 6);
    s.p0[1] = std::nanf("");
    expect_refused(s, "not finite");
    s = make_stroke(10, 10, 10, 12, 10, 10, 6);
    s.p1[2] = INFINITY;
    expect_refused(s, "not finite");
    s = make_stroke(10, 10, 10, 12, 10, 10, 6);
    s.extent[1] = 0.0f;
    expect_refused(s, "extent");
    s.extent[1] = -2.0f;
    expect_refused(s, "extent");
    s = make_stroke(10, 10, 10, 12, 10, 10, 6);
    s.orientation.w = 0.0f;
    expect_refused(s, "quaternion");
    EXPECT_THROW(f.executer.apply(f.svo, "no_such_tool", make_stroke(1, 1, 1, 1, 1, 1, 2)), StrokeError);
    EXPECT_THROW(f.executer.apply(f.svo, "../voxel_state", make_stroke(1, 1, 1, 1, 1, 1, 2)), StrokeError);
    const VoxelStateSnapshot after = f.state.snapshot();
    EXPECT_EQ(0, std::memcmp(before.nodes.data(), after.nodes.data(), before.nodes.size() * sizeof(pv_node)));
}

TEST(ToolExecuter, OutOfRangeWeightIsClampedAndAScaledQuaternionNormalised) {
    Fixture a(6), b(6);
    pv_stroke s = make_stroke(30, 30, 30, 34, 31, 30, 9);
    a.executer.apply(a.svo, "add", s);
    s.weight = 1.7f;          // clamped to 1
    s.orientation.x *= 2.0f;  // normalised
    s.orientation.y *= 2.0f;
    s.orientation.z *= 2.0f;
    s.orientation.w *= 2.0f;
    b.executer.apply(b.svo, "add", s);
    EXPECT_EQ(a.voxels().size(), b.voxels().size());
    pv_stroke zero = make_stroke(50, 50, 50, 50, 50, 50, 8);
    zero.weight = -0.5f;  // clamped to 0: a tip of no size
    const size_t before = b.voxels().size();
    b.executer.apply(b.svo, "add", zero);
    EXPECT_EQ(b.voxels().size(), before);
}

TEST(ToolExecuter, RunningOutOfNodesRollsTheSegmentBackByteForByte) {
    Fixture f(8, 1500, 2);
    f.executer.apply(f.svo, "add", make_stroke(40, 40, 40, 40, 40, 40, 10));
    const VoxelStateSnapshot before = f.state.snapshot();
    const StrokeStats stats = f.executer.apply(f.svo, "add", make_stroke(100, 100, 100, 200, 180, 150, 40));
    EXPECT_EQ(stats.status, SegmentStatus::kNeedMemory);
    EXPECT_FALSE(stats.changed);
    PV_EXPECT_VALID(f.state);
    const VoxelStateSnapshot after = f.state.snapshot();
    EXPECT_EQ(std::memcmp(after.nodes.data(), before.nodes.data(), sizeof(pv_node) * before.nodes.size()), 0);
    EXPECT_EQ(std::memcmp(after.heap.data(), before.heap.data(), sizeof(pv_heap_set) * before.heap.size()),
              0);
    EXPECT_EQ(after.heads, before.heads);
}

// Work lists far too short for the segment: it overflows, is rolled back, the lists grow and it
// runs again, and lands exactly what an executer with ample lists lands (for add, the voxels
// within the sphere's radius, counted here). smooth, which descends everywhere, overflows the
// grown lists once more and lands whole too.
TEST(ToolExecuter, WorkListsTooShortGrowAndTheSegmentStillLandsWhole) {
    Fixture ample(7);
    VoxelState state(test::runtime(), {.capacity_nodes = 1u << 18, .heap_sets = 32, .max_svos = 2});
    ToolExecuter tight(state, {.list_entries = 1});
    const SvoId svo = state.create_svo(7);
    const auto voxels = [&] { return leaf_voxels(state.snapshot(), state.root(svo), 7); };

    const pv_stroke dab = make_stroke(60.3f, 58.6f, 61.2f, 60.3f, 58.6f, 61.2f, 30.0f);
    const StrokeStats grown = tight.apply(svo, "add", dab);
    ASSERT_EQ(grown.status, SegmentStatus::kApplied);
    EXPECT_GT(grown.attempts, 1u);
    PV_EXPECT_VALID(state);
    ASSERT_EQ(ample.executer.apply(ample.svo, "add", dab).status, SegmentStatus::kApplied);
    EXPECT_EQ(voxels().size(), count_sphere(7, 60.3f, 58.6f, 61.2f, 15.0f));
    EXPECT_EQ(voxels(), ample.voxels());

    // The lists keep their size: a dab like the first runs once.
    const pv_stroke again = make_stroke(70.1f, 62.4f, 55.7f, 70.1f, 62.4f, 55.7f, 30.0f);
    EXPECT_EQ(tight.apply(svo, "add", again).attempts, 1u);
    ample.executer.apply(ample.svo, "add", again);

    pv_stroke smooth = make_stroke(64, 60, 58, 66, 60, 58, 34);
    smooth.weight = 0.5f;
    const StrokeStats smoothed = tight.apply(svo, "smooth", smooth);
    ASSERT_EQ(smoothed.status, SegmentStatus::kApplied);
    EXPECT_GT(smoothed.attempts, 1u);
    PV_EXPECT_VALID(state);
    ASSERT_EQ(ample.executer.apply(ample.svo, "smooth", smooth).status, SegmentStatus::kApplied);
    EXPECT_EQ(voxels(), ample.voxels());
}

TEST(ToolExecuter, ListsEveryToolInTheFolder) {
    std::vector<std::string> names;
    for (const ToolInfo& t : list_tools()) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"add", "buildup", "flatten", "inflate", "move", "paint",
                                               "remove", "smooth"}));
    for (const ToolInfo& t : list_tools()) {
        EXPECT_EQ(t.weight_mode,
                  t.name == "add" || t.name == "remove" || t.name == "inflate" || t.name == "flatten"
                      ? WeightMode::kScalesTip
                      : WeightMode::kStrength)
            << t.name;
        // smooth and move declare their falloff; the others read no parameter.
        if (t.name == "smooth" || t.name == "move") {
            ASSERT_EQ(t.params.size(), 1u) << t.name;
            EXPECT_EQ(t.params[0].name, "falloff");
            EXPECT_EQ(t.params[0].min, 0.0f);
            EXPECT_EQ(t.params[0].max, 1.0f);
            EXPECT_EQ(t.params[0].default_value, 0.5f);
        } else {
            EXPECT_TRUE(t.params.empty()) << t.name;
        }
    }
    EXPECT_EQ(tool_info("smooth").params.size(), 1u);
    EXPECT_THROW(tool_info("carve"), StrokeError);
}

// A copy of the data folder with one broken tool beside the real ones.
TEST(ToolExecuter, ABrokenToolNamesItsFileAndLineAndTheOthersKeepWorking) {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("polyvox_tools_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(fs::path(POLYVOX_SOURCE_DIR) / "kernels", root / "kernels", fs::copy_options::recursive);
    fs::copy(fs::path(POLYVOX_SOURCE_DIR) / "include", root / "include", fs::copy_options::recursive);
    {
        std::ofstream broken(root / "kernels/tools/broken.cl");
        broken << "// @weight strength\n\nint tool_descend(const pv_node* node, const pv_cube* cube, const "
                  "pv_stroke* s) {\n"
                  "    return undeclared_thing;\n}\n";
    }
    ::setenv("POLYVOX_DATA_DIR", root.c_str(), 1);
    Fixture f(6);
    f.executer.load("add");
    try {
        f.executer.load("broken");
        ADD_FAILURE() << "the broken tool built";
    } catch (const ToolBuildError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("kernels/tools/broken.cl line 4"), std::string::npos) << what;
        EXPECT_NE(what.find("undeclared_thing"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(f.executer.apply(f.svo, "add", make_stroke(8, 8, 8, 8, 8, 8, 4)));
    EXPECT_FALSE(f.voxels().empty());

    // A header that does not parse: the tool is listed, loading it names the file and the line,
    // and hot reload hands back the same line.
    std::ofstream(root / "kernels/tools/badheader.cl") << "// @weight strength\n// @param falloff 0 1 2\n";
    bool listed = false;
    for (const ToolInfo& t : list_tools()) listed = listed || t.name == "badheader";
    EXPECT_TRUE(listed);
    try {
        f.executer.load("badheader");
        ADD_FAILURE() << "the tool with a bad header loaded";
    } catch (const ToolBuildError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "kernels/tools/badheader.cl line 2: @param falloff: the default 2 is outside 0..1");
    }
    EXPECT_EQ(f.executer.reload("badheader").value_or("built"),
              "kernels/tools/badheader.cl line 2: @param falloff: the default 2 is outside 0..1");
    EXPECT_NO_THROW(f.executer.apply(f.svo, "add", make_stroke(20, 8, 8, 20, 8, 8, 4)));
    ::unsetenv("POLYVOX_DATA_DIR");
    fs::remove_all(root);
}

}  // namespace
}  // namespace pv
