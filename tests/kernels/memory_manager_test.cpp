// The Memory Manager: balancing badly unbalanced free lists, the reduction, reports, growth and
// culling, each checked with the validator.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>

#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/memory_manager.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "support/test_heaps.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

using test::set_free_lists;

struct Case {
    const char* name;
    uint32_t sets;
    std::vector<uint32_t> lengths;
};

Case all_in_one(uint32_t sets, uint32_t nodes) {
    std::vector<uint32_t> l(sets, 0);
    l[0] = nodes;
    return {"all in set 0", sets, l};
}

Case one_empty(uint32_t sets, uint32_t per_set, uint32_t empty) {
    std::vector<uint32_t> l(sets, per_set);
    l[empty] = 0;
    return {"one empty among full", sets, l};
}

Case random_lengths(uint32_t sets, uint32_t max_length, uint32_t seed) {
    return {"random lengths", sets, test::random_lengths(sets, max_length, seed)};
}

uint32_t total(const std::vector<uint32_t>& lengths) {
    return static_cast<uint32_t>(test::total_length(lengths));
}

// Runs `passes` single passes, validating after each, and returns the spread after each.
std::vector<uint32_t> spreads_over_passes(VoxelState& state, MemoryManager& mm, uint32_t passes,
                                          uint64_t nodes) {
    std::vector<uint32_t> spreads;
    for (uint32_t p = 0; p < passes; ++p) {
        const HeapBalance b = mm.balance(1);
        EXPECT_EQ(b.total, nodes) << "after pass " << p + 1 << " nodes were lost or duplicated";
        const ValidationReport report = validate(state.snapshot());
        EXPECT_TRUE(report.ok()) << "after pass " << p + 1 << ":\n" << report.to_string();
        EXPECT_EQ(report.free_nodes, nodes);
        spreads.push_back(b.spread());
    }
    return spreads;
}

TEST(Balancing, TheReductionMatchesTheHost) {
    const Case c = random_lengths(100, 300, 7);
    VoxelState state(test::runtime(),
                     {.capacity_nodes = total(c.lengths), .heap_sets = c.sets, .max_svos = 1});
    set_free_lists(state, c.lengths, 1);
    MemoryManager mm(state);
    const HeapBalance b = mm.measure();
    EXPECT_EQ(b.min_length, *std::min_element(c.lengths.begin(), c.lengths.end()));
    EXPECT_EQ(b.max_length, *std::max_element(c.lengths.begin(), c.lengths.end()));
    EXPECT_EQ(b.total, total(c.lengths));
}

// docs/memory.md states these bounds for the design's procedure (sixteen-link walks): the
// max - min spread is at most half the initial spread after 8 passes and a fifth after 32.
// Balancing is a local exchange along the edges of a binary tree, so it narrows gross
// imbalances over tens of passes, not one.
constexpr double kSpreadShareAfter8 = 0.5;
constexpr double kSpreadShareAfter32 = 0.2;

class BalancingBound : public ::testing::TestWithParam<Case> {};

TEST_P(BalancingBound, SpreadShrinksToTheDocumentedBoundAndTheHeapStaysValid) {
    const Case& c = GetParam();
    const uint32_t nodes = total(c.lengths);
    VoxelState state(test::runtime(), {.capacity_nodes = nodes, .heap_sets = c.sets, .max_svos = 1});
    set_free_lists(state, c.lengths, 3);
    MemoryManager mm(state);
    const uint32_t initial = mm.measure().spread();
    const std::vector<uint32_t> spreads = spreads_over_passes(state, mm, 32, nodes);
    EXPECT_LT(spreads.front(), initial) << c.name << ": the first pass did not narrow the spread";
    if (std::getenv("PV_PRINT_SPREADS")) {
        std::printf("| %s | %u | %u |", c.name, c.sets, initial);
        for (int p : {1, 2, 4, 8, 16, 32}) std::printf(" %u |", spreads[size_t(p - 1)]);
        std::printf("\n");
    }
    EXPECT_LE(spreads[7], kSpreadShareAfter8 * initial) << c.name << " with " << c.sets << " sets: spread "
                                                        << spreads[7] << " after 8 passes, from " << initial;
    EXPECT_LE(spreads[31], kSpreadShareAfter32 * initial)
        << c.name << " with " << c.sets << " sets: spread " << spreads[31] << " after 32 passes, from "
        << initial;
}

INSTANTIATE_TEST_SUITE_P(Heaps, BalancingBound,
                         ::testing::Values(all_in_one(64, 64 * 40), all_in_one(100, 100 * 30),
                                           one_empty(64, 500, 17), one_empty(37, 800, 0),
                                           random_lengths(128, 1000, 11), random_lengths(77, 500, 5)),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             std::string name = param.param.name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name + "_" + std::to_string(param.param.sets) + "_sets";
                         });

TEST(Balancing, ABalancedHeapStaysBalanced) {
    VoxelState state(test::runtime(), {.capacity_nodes = 64 * 100 + 5, .heap_sets = 64, .max_svos = 1});
    MemoryManager mm(state);
    EXPECT_LE(mm.measure().spread(), 1u);
    EXPECT_LE(mm.balance(3).spread(), 1u);
    PV_EXPECT_VALID(state);
}

TEST(MemoryReportTest, SaysHowMuchIsUsedAndHowUrgent) {
    VoxelState state(test::runtime(), {.capacity_nodes = 1u << 16, .heap_sets = 16, .max_svos = 2});
    MemoryManager mm(state);
    MemoryReport r = mm.report();
    EXPECT_EQ(r.capacity_nodes, 1u << 16);
    EXPECT_EQ(r.free_nodes, 1u << 16);
    EXPECT_EQ(r.used_nodes, 0u);
    EXPECT_EQ(r.capacity_bytes, (1u << 16) * sizeof(pv_node));
    EXPECT_EQ(r.min_set_length, 4096u);
    EXPECT_DOUBLE_EQ(r.mean_set_length, 4096.0);
    EXPECT_EQ(r.level, MemoryLevel::kOk);
    EXPECT_NE(r.summary().find("ok"), std::string::npos);

    // After painting, the report agrees with the validator and with the heap itself.
    ToolExecuter executer(state);
    const SvoId svo = state.create_svo(8);
    for (int i = 0; i < 3; ++i)
        ASSERT_EQ(
            executer
                .apply(svo, "add",
                       make_stroke(20.0f + 30.0f * float(i), 30, 30, 20.0f + 30.0f * float(i), 200, 200, 9))
                .status,
            SegmentStatus::kApplied);
    r = mm.report();
    const VoxelStateSnapshot snap = state.snapshot();
    EXPECT_EQ(r.used_nodes, validate(snap).used_nodes);
    EXPECT_EQ(r.used_nodes + r.free_nodes, r.capacity_nodes);
    EXPECT_EQ(r.used_bytes, r.used_nodes * sizeof(pv_node));
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const pv_heap_set& h : snap.heap) lo = std::min(lo, h.length), hi = std::max(hi, h.length);
    EXPECT_EQ(r.min_set_length, lo);
    EXPECT_EQ(r.max_set_length, hi);
    EXPECT_EQ(r.level, classify(r.capacity_nodes, r.free_nodes));
    EXPECT_GT(r.used_nodes, r.capacity_nodes / 3) << "the strokes should have used a third of the buffer";
    EXPECT_NE(r.level, MemoryLevel::kOk) << r.summary();
}

TEST(MemoryReportTest, FlagsAnImbalancedHeap) {
    std::vector<uint32_t> lengths(8, 1000);
    lengths[3] = 100;
    VoxelState state(test::runtime(), {.capacity_nodes = 7100, .heap_sets = 8, .max_svos = 1});
    set_free_lists(state, lengths, 9);
    MemoryManager mm(state);
    EXPECT_TRUE(mm.report().needs_balancing);
    mm.balance(8);
    EXPECT_FALSE(mm.report().needs_balancing) << mm.report().summary();
}

TEST(Growth, ThreadsTheNewNodesIntoEverySetAndKeepsThePainting) {
    VoxelState state(test::runtime(), {.capacity_nodes = 20000, .heap_sets = 8, .max_svos = 2});
    ToolExecuter executer(state);
    MemoryManager mm(state);
    const SvoId svo = state.create_svo(7);
    ASSERT_EQ(executer.apply(svo, "add", make_stroke(40, 40, 40, 70, 60, 50, 16)).status,
              SegmentStatus::kApplied);
    const auto voxels = leaf_voxels(state.snapshot(), state.root(svo), 7);
    const uint64_t free_before = state.free_nodes();
    const uint32_t generation = state.data_generation();

    const GrowResult grown = mm.grow({});
    ASSERT_TRUE(grown.grown) << grown.reason;
    EXPECT_EQ(grown.capacity_before, 20000u);
    EXPECT_EQ(grown.capacity_after, 40000u);
    EXPECT_EQ(state.capacity(), 40000u);
    EXPECT_NE(state.data_generation(), generation);
    EXPECT_EQ(state.free_nodes(), free_before + 20000);
    PV_EXPECT_VALID(state);
    EXPECT_LE(mm.measure().spread(), 2 * kDesignWalkLinks);
    const auto after = leaf_voxels(state.snapshot(), state.root(svo), 7);
    ASSERT_EQ(after.size(), voxels.size());
    for (size_t i = 0; i < after.size(); ++i) ASSERT_EQ(after[i].rgba, voxels[i].rgba);
    // The whole buffer is new to the renderer.
    const auto ranges = state.take_changed_ranges();
    ASSERT_EQ(ranges.size(), 1u);
    EXPECT_EQ(ranges[0], (NodeRange{0, 40000}));
}

TEST(Growth, IsRefusedAtThePolicyCapWithAReason) {
    VoxelState state(test::runtime(), {.capacity_nodes = 4096, .heap_sets = 8, .max_svos = 1});
    MemoryManager mm(state);
    const GrowResult capped = mm.grow({.max_capacity_nodes = 4096});
    EXPECT_FALSE(capped.grown);
    EXPECT_NE(capped.reason.find("limit"), std::string::npos) << capped.reason;
    EXPECT_EQ(state.capacity(), 4096u);
    const GrowResult partial = mm.grow({.max_capacity_nodes = 6000});
    EXPECT_TRUE(partial.grown);
    EXPECT_EQ(state.capacity(), 6000u);
    PV_EXPECT_VALID(state);
}

TEST(Culling, FreesTheDeepestLevelAndKeepsTheShapeAtHalfTheResolution) {
    VoxelState state(test::runtime(), {.capacity_nodes = 1u << 17, .heap_sets = 16, .max_svos = 1});
    ToolExecuter executer(state);
    MemoryManager mm(state);
    const SvoId svo = state.create_svo(7);
    pv_stroke s = make_stroke(64, 64, 64, 64, 64, 64, 60);
    s.colour[0] = 1.0f, s.colour[1] = 0.5f, s.colour[2] = 0.0f;
    ASSERT_EQ(executer.apply(svo, "add", s).status, SegmentStatus::kApplied);
    const uint64_t nodes_before = count_tree_nodes(state.snapshot(), state.root(svo));
    const auto fine = leaf_voxels(state.snapshot(), state.root(svo), 7);

    const CullResult culled = mm.cull(svo, {});
    ASSERT_TRUE(culled.culled) << culled.reason;
    EXPECT_EQ(culled.depth_before, 7u);
    EXPECT_EQ(culled.depth_after, 6u);
    EXPECT_EQ(state.depth(svo), 6u);
    PV_EXPECT_VALID(state);
    const uint64_t nodes_after = count_tree_nodes(state.snapshot(), state.root(svo));
    EXPECT_LT(nodes_after, nodes_before / 2);
    EXPECT_EQ(culled.nodes_freed, nodes_before - nodes_after);

    // Same shape at half the resolution: the coarse voxels cover (nearly) the same volume.
    const auto coarse = leaf_voxels(state.snapshot(), state.root(svo), 6);
    const double fine_volume = double(fine.size()), coarse_volume = 8.0 * double(coarse.size());
    EXPECT_NEAR(coarse_volume / fine_volume, 1.0, 0.08)
        << fine.size() << " fine, " << coarse.size() << " coarse";
    for (const LeafVoxel& v : coarse) {
        const double dx = v.i + 0.5 - 32, dy = v.j + 0.5 - 32, dz = v.k + 0.5 - 32;
        ASSERT_LE(std::sqrt(dx * dx + dy * dy + dz * dz), 15.0 + 1.0) << "a coarse voxel outside the sphere";
        ASSERT_EQ(v.rgba, fine.front().rgba);
    }
}

TEST(Culling, IsRefusedAtTheCoarsestDepth) {
    VoxelState state(test::runtime(), {.capacity_nodes = 1024, .heap_sets = 4, .max_svos = 1});
    MemoryManager mm(state);
    const SvoId svo = state.create_svo(PV_MIN_DEPTH);
    const CullResult r = mm.cull(svo, {});
    EXPECT_FALSE(r.culled);
    EXPECT_NE(r.reason.find("coarsest"), std::string::npos) << r.reason;
    EXPECT_EQ(state.depth(svo), PV_MIN_DEPTH);
    PV_EXPECT_VALID(state);
}

}  // namespace
}  // namespace pv
