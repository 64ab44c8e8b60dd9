// Voxel State figures: heap initialisation per million nodes, and allocation / free throughput
// of heap.clh per work item on the OpenCL device.
#include <benchmark/benchmark.h>

#include "bench_context.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

void BM_HeapInit(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    const auto nodes = static_cast<uint32_t>(st.range(0));
    for (auto _ : st) {
        VoxelState state(rt, {.capacity_nodes = nodes, .max_svos = 4});
        rt.finish();  // the constructor only queues the threading of the free lists
        benchmark::DoNotOptimize(state.data_buffer());
    }
    st.counters["nodes"] = nodes;
    st.SetItemsProcessed(int64_t(st.iterations()) * nodes);
}
BENCHMARK(BM_HeapInit)->Arg(1 << 20)->Arg(1 << 22)->Unit(benchmark::kMillisecond)->UseRealTime();

// Runs attach_children (tests/kernels/heap_exercise.cl) on `parents`, one work item each, and
// returns the children it made.
std::vector<uint32_t> attach(cl::Runtime& rt, VoxelState& state, cl_kernel kernel,
                             const std::vector<uint32_t>& parents, uint32_t fanout) {
    const auto count = static_cast<uint32_t>(parents.size());
    cl::Buffer parent_buf = rt.buffer(sizeof(uint32_t) * count, "parents");
    rt.write(parent_buf.get(), 0, sizeof(uint32_t) * count, parents.data());
    cl::Buffer children = rt.buffer(sizeof(uint32_t) * count * fanout, "children");
    cl::Buffer allocated = rt.buffer(sizeof(uint32_t) * count, "allocated");
    cl::set_args(kernel, state.data_buffer(), state.heap_buffer(), parent_buf, count, fanout, children,
                 allocated);
    rt.run(kernel, count, "attach_children");
    std::vector<uint32_t> out(size_t{count} * fanout);
    rt.read(children.get(), 0, sizeof(uint32_t) * out.size(), out.data());
    return out;
}

// Every work item (one per heap set) allocates 8 nodes as children of its own leaf and frees them
// again: two launches per iteration, so at small sizes the launch cost dominates.
void BM_AllocFree(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    VoxelState state(rt, {.capacity_nodes = 1u << 22, .max_svos = 1});
    const uint32_t sets = state.heap_sets();
    const uint32_t fanout = 8;
    cl_program program = test::test_program("heap_exercise.cl");
    cl::Kernel attach_kernel = rt.kernel(program, "attach_children");
    cl::Kernel detach_kernel = rt.kernel(program, "detach_children");

    // A real tree to hang the work on: leaves at level 4, `sets` of them as parents.
    std::vector<uint32_t> level{state.root(state.create_svo())};
    while (level.size() < sets) {
        level.resize(std::min<size_t>(level.size(), sets));
        level = attach(rt, state, attach_kernel.get(), level, 8);
    }
    level.resize(sets);

    cl::Buffer parent_buf = rt.buffer(sizeof(uint32_t) * sets, "parents");
    rt.write(parent_buf.get(), 0, sizeof(uint32_t) * sets, level.data());
    cl::Buffer children = rt.buffer(sizeof(uint32_t) * sets * fanout, "children");
    cl::Buffer allocated = rt.buffer(sizeof(uint32_t) * sets, "allocated");
    cl::set_args(attach_kernel.get(), state.data_buffer(), state.heap_buffer(), parent_buf, sets, fanout,
                 children, allocated);
    cl::set_args(detach_kernel.get(), state.data_buffer(), state.heap_buffer(), parent_buf, sets);
    for (auto _ : st) {
        rt.run(attach_kernel.get(), sets, "attach_children");
        rt.run(detach_kernel.get(), sets, "detach_children");
        rt.finish();
    }
    const ValidationReport report = validate(state.snapshot());
    if (!report.ok()) st.SkipWithError(report.to_string().c_str());
    st.counters["work_items"] = sets;
    st.counters["nodes_per_s"] =
        benchmark::Counter(double(sets) * fanout * 2, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["nodes_per_s_per_item"] =
        benchmark::Counter(double(fanout) * 2, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AllocFree)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
