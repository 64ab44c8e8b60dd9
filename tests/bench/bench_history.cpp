// Undo and redo of one 0.3 m stroke in a Voxel State of 2^22 nodes (192 MiB), through the
// Engine: the exact path (the stroke's images written back on the device, node_images.h) and,
// in the same run, the rebuilding path it replaces (the whole state through the host and the
// free lists rebuilt), forced by changing the layout epoch before each undo.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench_context.h"
#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/replay.h"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void paint(interchange::Engine& e, std::vector<glm::vec3> points, float size) {
    interchange::PaintSegment prototype;
    prototype.layer = *e.selected();
    prototype.brush.tool = "add";
    prototype.brush.extent = glm::vec3(size);
    prototype.brush.colour = {0.8f, 0.3f, 0.2f, 1.0f};
    for (const interchange::PaintSegment& s : interchange::stroke_segments(points, prototype))
        if (!e.run(s).ok) throw std::runtime_error("bench_history: a segment was refused");
}

void BM_UndoRedoStroke(benchmark::State& st) {
    const bool rebuild = st.range(0) != 0;
    interchange::Engine e(bench::runtime(), {.voxel_state = {.capacity_nodes = 1u << 22}});
    e.run(interchange::CreateLayer{"canvas", {0, 0, 0}, {1, 0, 0, 0}, 0.002f, 10});
    // Some painting around it, then the stroke that is undone and redone: 0.3 m long, 4 cm wide.
    paint(e, {{0.2f, 0.2f, 0.2f}, {0.8f, 0.4f, 0.3f}}, 0.08f);
    paint(e, {{0.5f, 0.6f, 0.5f}, {0.7f, 0.7f, 0.7f}}, 0.06f);
    paint(e, {{0.4f, 0.4f, 0.6f}, {0.55f, 0.5f, 0.6f}, {0.7f, 0.45f, 0.6f}}, 0.04f);
    const size_t images = std::get<interchange::StrokeRecord>(*e.history().newest()).before.size();
    double undo_ms = 0.0, redo_ms = 0.0;
    for (auto _ : st) {
        if (rebuild) {
            st.PauseTiming();
            e.state().delete_svo(e.state().create_svo(8));  // a layout change the records did not see
            st.ResumeTiming();
        }
        auto t = std::chrono::steady_clock::now();
        if (!e.run(interchange::Undo{}).ok) throw std::runtime_error("bench_history: undo failed");
        e.state().runtime().finish();
        undo_ms += ms_since(t);
        t = std::chrono::steady_clock::now();
        if (!e.run(interchange::Redo{}).ok) throw std::runtime_error("bench_history: redo failed");
        e.state().runtime().finish();
        redo_ms += ms_since(t);
    }
    const double n = double(st.iterations());
    st.counters["undo_ms"] = undo_ms / n;
    st.counters["redo_ms"] = redo_ms / n;
    st.counters["node_images"] = double(images);
    st.counters["exact"] = double(e.totals().history_exact);
    st.counters["rebuilt"] = double(e.totals().history_rebuilt);
}
BENCHMARK(BM_UndoRedoStroke)
    ->ArgName("rebuild")
    ->Arg(0)
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_UndoRedoStroke)
    ->ArgName("rebuild")
    ->Arg(1)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
