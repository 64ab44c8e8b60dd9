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
        VoxelState state(rt, {.capacity_nodes = nodes, .max_svos = 4});  // constructor waits for the device
        benchmark::DoNotOptimize(state.data_buffer());
    }
    st.counters["nodes"] = nodes;
    st.SetItemsProcessed(int64_t(st.iterations()) * nodes);
}
BENCHMARK(BM_HeapInit)->Arg(1 << 20)->Arg(1 << 22)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every work item (one per heap set) allocates k nodes as children and frees them again.
void BM_AllocFree(benchmark::State& st) {
    cl::Runtime& rt = bench::runtime();
    VoxelState state(rt, {.capacity_nodes = 1u << 22, .max_svos = 1});
    const uint32_t sets = state.heap_sets();
    const uint32_t fanout = 7;  // child 7 links the parents into a chain
    const uint32_t root = state.root(state.create_svo());
    cl_program program = test::test_program("heap_exercise.cl");
    cl::Kernel attach = rt.kernel(program, "attach_children");
    cl::Kernel detach = rt.kernel(program, "detach_children");
    // Parents: `sets` distinct nodes (children of a chain under the root) to hang children on.
    VoxelStateSnapshot s = state.snapshot();
    std::vector<uint32_t> parents;
    for (uint32_t set = 0; set < sets; ++set) parents.push_back(s.heap[set].head);  // taken by hand below
    for (uint32_t set = 0; set < sets; ++set) {
        pv_heap_set& h = s.heap[set];
        const uint32_t n = h.head, next = s.nodes[n].child[PV_LINK_TAILWARD];
        h.head = next;
        s.nodes[next].child[PV_LINK_HEADWARD] = PV_NONE;
        --h.length;
        if (h.middle == n) h.middle = next, --h.after_middle;
        s.nodes[n] = pv_node{PV_META_EMPTY, {}, {}, {PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE, PV_NONE}};
    }
    // Hang the parents under the root as a chain through child 7, so the tree stays valid.
    uint32_t tail = root;
    for (uint32_t p : parents) s.nodes[tail].child[7] = p, tail = p;
    state.restore(s);
    cl::Buffer parent_buf = rt.buffer(sizeof(uint32_t) * sets, "parents");
    rt.write(parent_buf.get(), 0, sizeof(uint32_t) * sets, parents.data());
    cl::Buffer children = rt.buffer(sizeof(uint32_t) * sets * fanout, "children");
    cl::Buffer allocated = rt.buffer(sizeof(uint32_t) * sets, "allocated");
    cl::set_args(attach.get(), state.data_buffer(), state.heap_buffer(), parent_buf, sets, fanout, children, allocated);
    cl::set_args(detach.get(), state.data_buffer(), state.heap_buffer(), parent_buf, sets);
    for (auto _ : st) {
        rt.run(attach.get(), sets, "attach_children");
        rt.run(detach.get(), sets, "detach_children");
        rt.finish();
    }
    const ValidationReport report = validate(state.snapshot());
    if (!report.ok()) st.SkipWithError(report.to_string().c_str());
    st.counters["work_items"] = sets;
    st.counters["nodes_per_s"] = benchmark::Counter(double(sets) * fanout * 2, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["nodes_per_s_per_item"] =
        benchmark::Counter(double(fanout) * 2, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AllocFree)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
