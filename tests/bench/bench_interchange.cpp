// The Interchange's frame while painting, headless on PoCL + llvmpipe: input -> controls ->
// commands -> kernels (engine), upload of the changed ranges, render of both eyes at 540 x 300.
// Counters give each stage's mean milliseconds; edit-to-visible latency is 0 frames by design
// (render_interchange_tests checks it). And the demo painting (assets/strokes/demo.json) replayed
// through the Engine: milliseconds per segment, its large brushes included.
#include <benchmark/benchmark.h>

#include <chrono>
#include <sstream>

#include "bench_context.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/interchange/main_loop.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/render/renderer.h"

namespace pv {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void BM_PaintingFrame(benchmark::State& st) {
    const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
    gl::HeadlessGl gl;
    interchange::Engine engine(bench::runtime());
    interchange::MainLoop loop(engine);
    render::Renderer renderer(engine.state());
    gl::OffscreenTarget target(2 * w, h);
    engine.run(interchange::CreateLayer{"canvas", {-0.64f, 0.5f, -1.0f}, {1, 0, 0, 0}, 0.005f, 8});
    interchange::Brush brush;
    brush.extent = glm::vec3(0.04f);
    brush.colour = {0.8f, 0.3f, 0.2f, 1.0f};
    engine.run(interchange::SetBrush{brush});
    std::vector<render::View> eyes;
    for (int e = 0; e < 2; ++e) {
        render::View v = render::look_at({e ? 0.032f : -0.032f, 1.1f, 0.3f}, {0.0f, 1.0f, -0.6f}, 1.6f, w, h);
        v.x = e * w;
        eyes.push_back(v);
    }
    target.bind();
    renderer.upload();  // the first, whole-buffer upload is not a painting frame
    double engine_ms = 0, upload_ms = 0, render_ms = 0;
    int64_t frame = 0;
    for (auto _ : st) {
        // A figure-of-eight stroke in front of the viewer, held for 240 frames, then a new one.
        const float a = float(frame % 240) * 0.05f;
        input::InputFrame in;
        in.focused = true;
        in.time_ns = frame * 11'111'111;
        input::HandInput& hand = in.hand(input::Hand::kRight);
        hand.aim_valid = hand.grip_valid = true;
        hand.aim.position = hand.grip.position = {0.25f * std::sin(a), 1.0f + 0.15f * std::sin(2 * a), -0.5f};
        hand.trigger = frame % 240 == 239 ? 0.0f : 1.0f;
        ++frame;

        auto t = std::chrono::steady_clock::now();
        loop.step(in);
        engine_ms += ms_since(t);
        t = std::chrono::steady_clock::now();
        renderer.upload();
        upload_ms += ms_since(t);
        t = std::chrono::steady_clock::now();
        render::FrameDesc desc;
        for (const interchange::Layer& l : engine.layers())
            desc.svos.push_back({l.svo, l.position, l.orientation, l.voxel_size});
        for (const render::View& v : eyes) renderer.draw(v, desc, &v == &eyes.front());
        renderer.end_frame();
        glFinish();
        render_ms += ms_since(t);
    }
    const double n = double(st.iterations());
    st.counters["engine_ms"] = engine_ms / n;
    st.counters["upload_ms"] = upload_ms / n;
    st.counters["render_ms"] = render_ms / n;
    st.counters["segments"] = double(engine.totals().segments) / n;
}
BENCHMARK(BM_PaintingFrame)
    ->ArgNames({"w", "h"})
    ->Args({540, 300})
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DemoReplay(benchmark::State& st) {
    const interchange::ReplayScript script =
        interchange::load_replay(std::string(POLYVOX_SOURCE_DIR) + "/assets/strokes/demo.json");
    interchange::ReplaySummary summary;
    for (auto _ : st) {
        st.PauseTiming();
        interchange::Engine engine(bench::runtime());
        std::ostringstream log;
        st.ResumeTiming();
        summary = interchange::replay(engine, script, log, false);
        if (summary.failed > 0) st.SkipWithError(("the demo replay failed: " + log.str()).c_str());
    }
    st.counters["segments"] = double(summary.segments);
    st.counters["ms_per_segment"] = summary.ms_per_segment();
}
BENCHMARK(BM_DemoReplay)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
