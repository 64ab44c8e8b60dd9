// Strokes are transactions: a segment that runs out of memory leaves all three buffers byte for
// byte as they were; the Interchange's retry loop grows, culls or refuses, and the result of a
// grown retry is the result with ample memory.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "polyvox/interchange/paint_segment.h"
#include "polyvox/voxel_state/journal.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

void expect_same_buffers(const VoxelStateSnapshot& a, const VoxelStateSnapshot& b) {
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    ASSERT_EQ(a.heap.size(), b.heap.size());
    size_t first_difference = a.nodes.size();
    for (size_t n = 0; n < a.nodes.size() && first_difference == a.nodes.size(); ++n)
        if (std::memcmp(&a.nodes[n], &b.nodes[n], sizeof(pv_node)) != 0) first_difference = n;
    EXPECT_EQ(first_difference, a.nodes.size())
        << "the Data Buffer differs first at node " << first_difference;
    EXPECT_EQ(std::memcmp(a.heap.data(), b.heap.data(), sizeof(pv_heap_set) * a.heap.size()), 0)
        << "the Heap Buffer differs";
    EXPECT_EQ(a.heads, b.heads) << "the Head Buffer differs";
}

// A long, thick stroke: far more nodes than the small buffers below hold.
pv_stroke big_stroke() {
    pv_stroke s = make_stroke(30, 40, 50, 200, 190, 120, 36);
    s.colour[0] = 0.2f, s.colour[1] = 0.6f, s.colour[2] = 0.9f;
    return s;
}

struct Scene {
    Scene(uint32_t capacity, uint32_t sets)
        : state(test::runtime(), {.capacity_nodes = capacity, .heap_sets = sets, .max_svos = 2}),
          executer(state),
          memory(state),
          svo(state.create_svo(8)) {
        // Something painted first, which must survive everything below.
        EXPECT_EQ(executer.apply(svo, "add", make_stroke(60, 200, 60, 90, 210, 70, 12)).status,
                  SegmentStatus::kApplied);
    }
    std::vector<LeafVoxel> voxels() const {
        return leaf_voxels(state.snapshot(), state.root(svo), state.depth(svo));
    }

    VoxelState state;
    ToolExecuter executer;
    MemoryManager memory;
    SvoId svo;
};

// Room for the first stroke of a Scene, not for big_stroke() (about 75,000 nodes at depth 8).
constexpr uint32_t kTightNodes = 12000;
constexpr uint32_t kTightSets = 4;

// Paints dabs into a second SVO until they no longer fit, smaller and smaller, so that almost
// nothing is free.
void use_up_memory(ToolExecuter& executer, VoxelState& state) {
    const SvoId hog = state.create_svo(8);
    float x = 4;
    for (float diameter : {24.0f, 12.0f, 6.0f, 3.0f})
        for (int i = 0; i < 200; ++i, x += diameter + 2) {
            const float px = std::fmod(x, 250.0f), py = 4.0f + 8.0f * std::floor(x / 250.0f);
            if (executer.apply(hog, "add", make_stroke(px, py, 200, px, py, 200, diameter)).status ==
                SegmentStatus::kNeedMemory)
                break;
        }
}

TEST(StrokeTransaction, RunningOutMidStrokeRollsBackAllThreeBuffersExactly) {
    Scene scene(kTightNodes, kTightSets);
    const VoxelStateSnapshot before = scene.state.snapshot();
    const StrokeStats stats = scene.executer.apply(scene.svo, "add", big_stroke());
    ASSERT_EQ(stats.status, SegmentStatus::kNeedMemory);
    EXPECT_GT(stats.journal_entries, 0u) << "the segment should have begun before it ran dry";
    expect_same_buffers(scene.state.snapshot(), before);
    PV_EXPECT_VALID(scene.state);
}

TEST(StrokeTransaction, RemoveAndPaintThatRunDryRollBackToo) {
    for (const char* tool : {"remove", "paint"}) {
        VoxelState state(test::runtime(), {.capacity_nodes = 40000, .heap_sets = kTightSets, .max_svos = 2});
        ToolExecuter executer(state);
        const SvoId svo = state.create_svo(8);
        ASSERT_EQ(executer.apply(svo, "add", make_stroke(128, 128, 128, 128, 128, 128, 50)).status,
                  SegmentStatus::kApplied);
        use_up_memory(executer, state);
        const VoxelStateSnapshot before = state.snapshot();
        // Carving or recolouring across the ball splits its collapsed interior: far more than is left.
        pv_stroke across = make_stroke(90, 110, 120, 170, 140, 135, 16);
        across.colour[1] = 0.0f;
        const StrokeStats stats = executer.apply(svo, tool, across);
        EXPECT_EQ(stats.status, SegmentStatus::kNeedMemory) << tool;
        expect_same_buffers(state.snapshot(), before);
        PV_EXPECT_VALID(state);
    }
}

TEST(StrokeTransaction, TheJournalOfAFinishedSegmentUndoesItOnTheHost) {
    Scene scene(1u << 16, 16);
    const VoxelStateSnapshot before = scene.state.snapshot();
    ASSERT_EQ(scene.executer.apply(scene.svo, "add", make_stroke(100, 100, 100, 140, 120, 110, 20)).status,
              SegmentStatus::kApplied);
    VoxelStateSnapshot after = scene.state.snapshot();
    const JournalRecord record = scene.executer.last_journal();
    EXPECT_GT(record.entries.size(), 0u);
    undo_on_host(after, record);
    expect_same_buffers(after, before);
}

TEST(StrokeTransaction, AJournalTooSmallGrowsAndTheSegmentStillLandsWhole) {
    VoxelState small_journal_state(test::runtime(),
                                   {.capacity_nodes = 1u << 20, .heap_sets = 16, .max_svos = 1});
    VoxelState reference_state(test::runtime(), {.capacity_nodes = 1u << 20, .heap_sets = 16, .max_svos = 1});
    ToolExecuter small(small_journal_state, {.journal = true, .journal_entries = 1024});
    ToolExecuter reference(reference_state);
    const SvoId a = small_journal_state.create_svo(8), b = reference_state.create_svo(8);
    const StrokeStats grown = small.apply(a, "add", big_stroke());
    ASSERT_EQ(grown.status, SegmentStatus::kApplied);
    EXPECT_GT(grown.attempts, 1u);
    ASSERT_EQ(reference.apply(b, "add", big_stroke()).status, SegmentStatus::kApplied);
    EXPECT_EQ(leaf_voxels(small_journal_state.snapshot(), small_journal_state.root(a), 8),
              leaf_voxels(reference_state.snapshot(), reference_state.root(b), 8));
    PV_EXPECT_VALID(small_journal_state);
}

TEST(StrokeTransaction, GrowthAndRetryGiveTheSameResultAsAmpleMemory) {
    Scene tight(kTightNodes, kTightSets);
    Scene ample(1u << 21, kTightSets);
    const interchange::PaintResult r =
        interchange::paint_segment(tight.executer, tight.memory, tight.svo, "add", big_stroke());
    ASSERT_EQ(r.outcome, interchange::SegmentOutcome::kApplied) << (r.warnings.empty() ? "" : r.warnings[0]);
    EXPECT_GE(r.growths.size(), 1u);
    EXPECT_TRUE(r.culls.empty());
    EXPECT_GT(r.attempts, 1u);
    EXPECT_GT(tight.state.capacity(), kTightNodes);
    PV_EXPECT_VALID(tight.state);
    ASSERT_EQ(ample.executer.apply(ample.svo, "add", big_stroke()).status, SegmentStatus::kApplied);
    EXPECT_EQ(tight.voxels(), ample.voxels());
}

TEST(StrokeTransaction, WhenGrowthIsRefusedDetailIsCulledAndTheStrokeLandsCoarser) {
    Scene tight(kTightNodes, kTightSets);
    const size_t painted_before = tight.voxels().size();
    const interchange::PaintResult r = interchange::paint_segment(
        tight.executer, tight.memory, tight.svo, "add", big_stroke(), {.max_capacity_nodes = kTightNodes});
    ASSERT_EQ(r.outcome, interchange::SegmentOutcome::kApplied) << (r.warnings.empty() ? "" : r.warnings[0]);
    EXPECT_TRUE(r.growths.empty());
    ASSERT_GE(r.culls.size(), 1u);
    ASSERT_EQ(r.warnings.size(), r.culls.size());
    EXPECT_NE(r.warnings[0].find("detail"), std::string::npos) << r.warnings[0];
    EXPECT_EQ(tight.state.depth(tight.svo), 8u - r.culls.size());
    EXPECT_EQ(tight.state.capacity(), kTightNodes);
    PV_EXPECT_VALID(tight.state);
    // The earlier painting is still there, at the coarser depth, and the new stroke is in.
    const uint32_t levels = static_cast<uint32_t>(r.culls.size());
    const auto voxels = tight.voxels();
    EXPECT_GT(voxels.size(), 0u);
    const auto has_voxel_at = [&](float x, float y, float z) {
        const uint32_t i = uint32_t(x) >> levels, j = uint32_t(y) >> levels, k = uint32_t(z) >> levels;
        return std::any_of(voxels.begin(), voxels.end(),
                           [&](const LeafVoxel& v) { return v.i == i && v.j == j && v.k == k; });
    };
    EXPECT_TRUE(has_voxel_at(75, 205, 65))
        << "the first stroke was lost (" << painted_before << " voxels before)";
    EXPECT_TRUE(has_voxel_at(115, 115, 85)) << "the new stroke is missing";
}

TEST(StrokeTransaction, WhenNothingCanGrowOrBeCulledTheStrokeIsRefusedAndNothingIsPainted) {
    // Five nodes: the root and one free node per set. Even at depth 1 a stroke across the grid
    // needs two children from the root's work item, which has one.
    VoxelState state(test::runtime(), {.capacity_nodes = 5, .heap_sets = 4, .max_svos = 1});
    ToolExecuter executer(state);
    MemoryManager memory(state);
    const SvoId svo = state.create_svo(2);
    const interchange::PaintResult r = interchange::paint_segment(
        executer, memory, svo, "add", make_stroke(0.5f, 0.5f, 0.5f, 3.5f, 3.5f, 3.5f, 1.0f),
        {.max_capacity_nodes = 5});
    EXPECT_EQ(r.outcome, interchange::SegmentOutcome::kRefused);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.back().find("not applied"), std::string::npos) << r.warnings.back();
    EXPECT_NE(r.warnings.back().find("coarsest"), std::string::npos) << r.warnings.back();
    EXPECT_EQ(state.depth(svo), PV_MIN_DEPTH);
    EXPECT_EQ(state.capacity(), 5u);
    EXPECT_TRUE(leaf_voxels(state.snapshot(), state.root(svo), state.depth(svo)).empty());
    PV_EXPECT_VALID(state);
}

}  // namespace
}  // namespace pv
