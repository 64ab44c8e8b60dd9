// Renderer figures on the GL device (llvmpipe here): ms per stereo frame and rays per second for
// the reference painted scene (the demo) at Vive resolution (2 x 1080 x 1200) and at 2 x 540 x
// 300, nodes visited per ray, the process's CPU time per frame (llvmpipe's threads: steadier than
// wall time on a shared machine), a 1280 x 800 desktop view with adaptive resolution and the
// scale it settles at, and the cost of uploading a stroke's changed ranges to the GL copy.
#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <cstring>
#include <ctime>
#include <memory>

#include "bench_context.h"
#include "builtin_scenes.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/render/renderer.h"

namespace pv {
namespace {

// One context, Voxel State (default capacity, as the application runs) and painted scene for
// every benchmark: painting it takes seconds on PoCL.
struct World {
    gl::HeadlessGl gl;
    VoxelState state{bench::runtime()};
    ToolExecuter executer{state};
    render::Scene scene = render::build_builtin_scene("painted", state, executer);
    render::Renderer renderer{state};
    World() {
        renderer.upload();
        benchmark::AddCustomContext("gl_renderer", gl.gl_renderer());
        benchmark::AddCustomContext("gl_data_path", render::to_string(renderer.data_path().path));
    }
};

World& world() {
    static World w;
    return w;
}

double process_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

std::vector<render::View> eyes(const render::Scene& s, int w, int h) {
    std::vector<render::View> views;
    for (int e = 0; e < 2; ++e) {
        const glm::vec3 offset(e == 0 ? -0.032f : 0.032f, 0.0f, 0.0f);
        render::View v = render::look_at(s.eye + offset, s.target + offset, s.fovy, w, h);
        v.x = e * w;
        views.push_back(v);
    }
    return views;
}

// At full scale unless a third argument pins the trace's scale (percent).
void BM_StereoFrame(benchmark::State& st) {
    World& wd = world();
    const int w = int(st.range(0)), h = int(st.range(1));
    render::ResolutionPolicy pinned;
    pinned.pinned = st.range(2) > 0 ? float(st.range(2)) / 100.0f : 1.0f;
    wd.renderer.set_resolution_policy(pinned);
    gl::OffscreenTarget target(2 * w, h);
    target.bind();
    render::FrameDesc frame;
    frame.svos = wd.scene.svos;
    const std::vector<render::View> views = eyes(wd.scene, w, h);
    auto draw_frame = [&] {
        wd.renderer.upload();
        for (const render::View& v : views) wd.renderer.draw(v, frame);
        wd.renderer.end_frame();
        glFinish();
    };
    // One counted frame (outside the timing): rays and nodes per ray; it also warms llvmpipe's
    // shader variants.
    wd.renderer.set_counting(true);
    wd.renderer.reset_counters();
    draw_frame();
    const render::TraceCounters c = wd.renderer.counters();
    wd.renderer.set_counting(false);
    const double cpu0 = process_cpu_s();
    for (auto _ : st) draw_frame();
    st.counters["process_cpu_ms"] =
        benchmark::Counter(1e3 * (process_cpu_s() - cpu0), benchmark::Counter::kAvgIterations);
    st.counters["rays_per_s"] =
        benchmark::Counter(double(c.rays), benchmark::Counter::kIsIterationInvariantRate);
    st.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["rays"] = double(c.rays);
    st.counters["nodes_per_ray"] = c.visits_per_ray();
    st.counters["nodes_per_hit_ray"] = c.visits_per_hit_ray();
}
BENCHMARK(BM_StereoFrame)
    ->ArgNames({"w", "h", "scale_pct"})
    ->Args({540, 300, 100})
    ->Args({540, 300, 50})
    ->Args({1080, 1200, 100})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The desktop window's case: one 1280 x 800 view of the demo with adaptive resolution on a 60 Hz
// budget (the usual display), as the desktop mode runs it. It first runs until the scale has not
// changed for 45 frames (at most 300 frames), then times frames; `scale` is where it settled,
// `gpu_ms` the renderer's last measured GPU time per frame.
void BM_DesktopAdaptive(benchmark::State& st) {
    World& wd = world();
    const int w = 1280, h = 800;
    gl::OffscreenTarget target(w, h);
    target.bind();
    render::FrameDesc frame;
    frame.svos = wd.scene.svos;
    const render::View view = render::look_at(wd.scene.eye, wd.scene.target, wd.scene.fovy, w, h);
    wd.renderer.set_resolution_policy(render::parse_resolution_scale("auto", render::frame_budget_ms(60)));
    auto draw_frame = [&] {
        wd.renderer.upload();
        wd.renderer.draw(view, frame);
        wd.renderer.end_frame();
        glFinish();
    };
    int steady = 0, warm = 0;
    for (; warm < 300 && steady < 45; ++warm) {
        const float before = wd.renderer.resolution_scale();
        draw_frame();
        steady = wd.renderer.resolution_scale() == before ? steady + 1 : 0;
    }
    const double cpu0 = process_cpu_s();
    for (auto _ : st) draw_frame();
    st.counters["process_cpu_ms"] =
        benchmark::Counter(1e3 * (process_cpu_s() - cpu0), benchmark::Counter::kAvgIterations);
    st.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["scale"] = double(wd.renderer.resolution_scale());
    st.counters["gpu_ms"] = wd.renderer.last_gpu_ms();
    st.counters["warm_frames"] = double(warm);
    wd.renderer.set_resolution_policy({});
}
BENCHMARK(BM_DesktopAdaptive)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The desktop brush's pick (docs/desktop.md): after a 1280 x 720 frame of the demo is drawn and
// finished, reading back the depth the layers left, the whole window (what the window does each
// frame drawn outside a stroke) against one pixel (what a per-cursor read would cost).
void BM_DesktopDepthReadback(benchmark::State& st) {
    World& wd = world();
    const int w = 1280, h = 720;
    const bool whole = st.range(0) != 0;
    gl::OffscreenTarget target(w, h);
    target.bind();
    render::FrameDesc frame;
    frame.svos = wd.scene.svos;
    const render::View view = render::look_at(wd.scene.eye, wd.scene.target, wd.scene.fovy, w, h);
    wd.renderer.upload();
    wd.renderer.draw(view, frame);
    wd.renderer.end_frame();
    glFinish();
    std::vector<float> depth(size_t(w) * size_t(h));
    for (auto _ : st) {
        if (whole)
            glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
        else
            glReadPixels(w / 2, h / 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
        benchmark::DoNotOptimize(depth.data());
    }
    if (glGetError() != GL_NO_ERROR) st.SkipWithError("glReadPixels failed");
    st.counters["pixels"] = whole ? double(w) * double(h) : 1.0;
}
BENCHMARK(BM_DesktopDepthReadback)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// One paint stroke, then the upload of what the Voxel State reports as changed (the pages of 256
// nodes the stroke's journal touched, VoxelState::take_changed_ranges).
void BM_StrokeUpload(benchmark::State& st) {
    World& wd = world();
    const SvoId svo = wd.scene.svos.front().svo;
    uint64_t bytes = 0;
    int64_t n = 0;
    for (auto _ : st) {
        st.PauseTiming();
        const float x = 140.0f + float((n++ * 37) % 200);
        wd.executer.apply(svo, "paint", make_stroke(x, 120, 200, x + 20, 120, 200, 24));
        st.ResumeTiming();
        bytes = wd.renderer.upload().bytes;
    }
    st.counters["bytes"] = double(bytes);
    st.counters["bytes_per_s"] =
        benchmark::Counter(double(bytes), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StrokeUpload)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(8);

// The same stroke with only the nodes it really changed reported (found by comparing snapshots):
// what the upload costs once the Tool Executer reports the ranges it touched.
void BM_StrokeUploadTouchedRanges(benchmark::State& st) {
    World& wd = world();
    const SvoId svo = wd.scene.svos.front().svo;
    uint64_t bytes = 0, ranges = 0;
    int64_t n = 0;
    for (auto _ : st) {
        st.PauseTiming();
        {
            // The two snapshots (the whole Data Buffer each) are freed here, outside the timing:
            // unmapping 2 x 192 MiB takes tens of ms, far more than the upload itself.
            const VoxelStateSnapshot before = wd.state.snapshot();
            const float x = 140.0f + float((n++ * 37) % 200);
            wd.executer.apply(svo, "paint", make_stroke(x, 120, 200, x + 20, 120, 200, 24));
            const VoxelStateSnapshot after = wd.state.snapshot();
            wd.state.take_changed_ranges();
            for (uint32_t i = 0; i < wd.state.capacity(); ++i)
                if (std::memcmp(&before.nodes[i], &after.nodes[i], sizeof(pv_node)) != 0)
                    wd.state.mark_changed({i, 1});
        }
        st.ResumeTiming();
        const render::UploadStats up = wd.renderer.upload();
        bytes = up.bytes;
        ranges = up.ranges;
    }
    st.counters["bytes"] = double(bytes);
    st.counters["ranges"] = double(ranges);
}
BENCHMARK(BM_StrokeUploadTouchedRanges)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
