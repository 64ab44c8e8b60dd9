// Tool Executer figures: ms per stroke segment and leaf voxels written per second for add,
// remove and paint with spherical tips at depth 10, on the OpenCL device and in the CPU
// reference; memory for a solid sphere of radius 100.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_context.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/reference_tools.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv {
namespace {

constexpr uint32_t kDepth = 10;

// Voxels whose centres lie within r of a point or a 20-voxel segment: the work done per stroke.
double voxels_written(double r, double length) { return M_PI * r * r * (4.0 / 3.0 * r + length); }

// The n-th stroke position: a walk through the grid, so no stroke repeats its predecessor's work.
pv_stroke stroke_at(int64_t n, float radius, float length) {
    const float x = 400.0f + float((n * 67) % 224), y = 400.0f + float((n * 131) % 224), z = 512.0f;
    return make_stroke(x, y, z, x + length, y, z, 2.0f * radius);
}

struct Scene {
    VoxelState state{bench::runtime(), {.capacity_nodes = 1u << 22, .max_svos = 2}};
    ToolExecuter executer{state};
    SvoId svo = state.create_svo(kDepth);
    void reset() {
        state.delete_svo(svo);
        svo = state.create_svo(kDepth);
    }
    // A slab of material for remove and paint to work on, grid-aligned (x, y 384..640, z 480..544)
    // so it collapses into few nodes, and every stroke of the walk lands inside it. (A far larger
    // slab exhausts single heap sets on the way down, before aggregation folds the faces back:
    // the Memory Manager's balancing is what lifts that limit.)
    void fill_slab() {
        pv_stroke slab = make_stroke(512, 512, 512, 512, 512, 512, 256);
        slab.shape = PV_TIP_BOX;
        slab.extent[2] = 64;
        executer.apply(svo, "add", slab);
    }
};

void BM_Stroke(benchmark::State& st, const char* tool) {
    const float radius = float(st.range(0)), length = float(st.range(1));
    Scene scene;
    const bool needs_material = std::string(tool) != "add";
    if (needs_material) scene.fill_slab();
    scene.executer.load(tool);  // its build is not a stroke's time
    int64_t n = 0;
    for (auto _ : st) {
        scene.executer.apply(scene.svo, tool, stroke_at(n++, radius, length));
        if (n % 64 == 0) {  // keep the tree from filling the buffer; not timed
            st.PauseTiming();
            scene.reset();
            if (needs_material) scene.fill_slab();
            st.ResumeTiming();
        }
    }
    st.counters["voxels_per_s"] =
        benchmark::Counter(voxels_written(radius, length), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Reference(benchmark::State& st, const char* tool) {
    const float radius = float(st.range(0)), length = float(st.range(1));
    reference::ReferenceSvo svo(kDepth);
    int64_t n = 0;
    for (auto _ : st) {
        svo.apply(tool, stroke_at(n++, radius, length));
        if (n % 64 == 0) {
            st.PauseTiming();
            svo = reference::ReferenceSvo(kDepth);
            st.ResumeTiming();
        }
    }
    st.counters["voxels_per_s"] =
        benchmark::Counter(voxels_written(radius, length), benchmark::Counter::kIsIterationInvariantRate);
}

void stroke_args(benchmark::internal::Benchmark* b) {
    b->ArgNames({"r", "len"});
    for (int r : {2, 8, 16, 32})
        for (int len : {0, 20}) b->Args({r, len});
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_Stroke, add, "add")->Apply(stroke_args);
BENCHMARK_CAPTURE(BM_Stroke, remove, "remove")->Apply(stroke_args);
BENCHMARK_CAPTURE(BM_Stroke, paint, "paint")->Apply(stroke_args);
BENCHMARK_CAPTURE(BM_Reference, add, "add")->Apply(stroke_args);

// Nodes and bytes per filled leaf voxel for a solid sphere of radius 100 at depth 10.
void BM_SphereMemory(benchmark::State& st) {
    Scene scene;
    for (auto _ : st) scene.executer.apply(scene.svo, "add", make_stroke(512, 512, 512, 512, 512, 512, 200));
    const VoxelStateSnapshot s = scene.state.snapshot();
    const uint64_t nodes = count_tree_nodes(s, scene.state.root(scene.svo));
    const double voxels = double(leaf_voxels(s, scene.state.root(scene.svo), kDepth).size());
    st.counters["nodes"] = double(nodes);
    st.counters["leaf_voxels"] = voxels;
    st.counters["bytes"] = double(nodes * sizeof(pv_node));
    st.counters["bytes_per_voxel"] = double(nodes * sizeof(pv_node)) / voxels;
}
BENCHMARK(BM_SphereMemory)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
