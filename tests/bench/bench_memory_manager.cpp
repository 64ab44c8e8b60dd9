// Memory Manager figures: one balancing pass against heap sets and nodes; the max - min spread
// after 1, 2, 4, 8 passes from random list lengths; doubling a Data Buffer of 2^22 nodes; and
// what the stroke journal costs, as stroke time with and without it.
#include <benchmark/benchmark.h>

#include "bench_context.h"
#include "polyvox/yggdrasil/memory_manager.h"
#include "polyvox/yggdrasil/tool_executer.h"
#include "support/test_heaps.h"

namespace pv {
namespace {

// One pass (two launches) over balanced lists of `nodes` nodes in `sets` sets: the cost of the
// kernel itself, waited for, without the reduction.
void BM_BalancePass(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    const auto sets = static_cast<uint32_t>(st.range(0));
    const auto nodes = static_cast<uint32_t>(st.range(1));
    VoxelState state(rt, {.capacity_nodes = nodes, .heap_sets = sets, .max_svos = 1});
    MemoryManager mm(state);
    for (auto _ : st) {
        mm.balance_journalled(1, nullptr, 0, nullptr);
        rt.finish();
    }
    st.counters["sets"] = sets;
    st.counters["nodes"] = nodes;
}
BENCHMARK(BM_BalancePass)
    ->ArgNames({"sets", "nodes"})
    ->ArgsProduct({{64, 1024, 65536}, {100000, 1000000, 10000000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// From random lengths (0..2 x mean): the spread as a share of the initial one.
void BM_BalanceSpread(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    const auto sets = static_cast<uint32_t>(st.range(0));
    const uint32_t mean = 1000000 / sets;
    const std::vector<uint32_t> lengths = test::random_lengths(sets, 2 * mean, 17);
    VoxelState state(rt, {.capacity_nodes = static_cast<uint32_t>(test::total_length(lengths)),
                          .heap_sets = sets,
                          .max_svos = 1});
    MemoryManager mm(state);
    for (auto _ : st) {
        st.PauseTiming();
        test::set_free_lists(state, lengths, 5);
        const double initial = mm.measure().spread();
        st.ResumeTiming();
        uint32_t done = 0;
        for (uint32_t passes : {1u, 2u, 4u, 8u}) {
            const HeapBalance b = mm.balance(passes - done);
            done = passes;
            st.counters["spread_" + std::to_string(passes)] = b.spread() / initial;
        }
        st.counters["initial_spread"] = initial;
    }
    st.counters["sets"] = sets;
}
BENCHMARK(BM_BalanceSpread)
    ->Arg(64)
    ->Arg(1024)
    ->Arg(65536)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GrowDouble(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    for (auto _ : st) {
        st.PauseTiming();
        auto state =
            std::make_unique<VoxelState>(rt, VoxelStateDesc{.capacity_nodes = 1u << 22, .max_svos = 1});
        MemoryManager mm(*state);
        st.ResumeTiming();
        const GrowResult r = mm.grow({.balance_passes = 0});
        if (!r.grown) st.SkipWithError(r.reason.c_str());
        st.PauseTiming();
        state.reset();
        st.ResumeTiming();
    }
    st.counters["nodes_before"] = 1u << 22;
    st.counters["bytes_copied"] = double(uint64_t{1} << 22) * sizeof(pv_node);
}
BENCHMARK(BM_GrowDouble)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

// Dabs and 20-voxel segments at depth 10, as in bench_tool_executer, with the journal on or off.
void BM_StrokeJournal(benchmark::State& st) {
    const float radius = float(st.range(0));
    const bool journal = st.range(1) != 0;
    VoxelState state(bench::runtime(), {.capacity_nodes = 1u << 22, .max_svos = 2});
    ToolExecuter executer(state, {.journal = journal});
    SvoId svo = state.create_svo(10);
    int64_t n = 0;
    uint64_t entries = 0;
    for (auto _ : st) {
        const float x = 400.0f + float((n * 67) % 224), y = 400.0f + float((n * 131) % 224);
        const StrokeStats s = executer.apply(svo, "add", make_stroke(x, y, 512, x + 20, y, 512, 2 * radius));
        entries += s.journal_entries;
        if (++n % 64 == 0) {
            st.PauseTiming();
            state.delete_svo(svo);
            svo = state.create_svo(10);
            st.ResumeTiming();
        }
    }
    st.counters["journal_entries"] = double(entries) / double(st.iterations());
}
BENCHMARK(BM_StrokeJournal)
    ->ArgNames({"r", "journal"})
    ->ArgsProduct({{8, 16, 32}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
