// A painting session, frame by frame: the 60-second, 90 Hz timeline of painting_timeline.h
// replayed headless through PaintingSession exactly as run_frames (frame_loop.cpp) drives it —
// input -> menu and controls -> commands -> Engine (the tick), the upload of the changed ranges,
// both eyes rendered at 540 x 300 into one target — on a fixed 90 Hz timeline clock (no sleeping).
// Reports the frame-time percentiles and the worst frame, each split into engine (controls,
// commands, kernels), menu (the rest of the tick), upload and render (glFinish included), and
// the frames of the undo, the layer operations and each tool's first stroke on their own. One
// iteration: the session is the measurement.
//
// Beside this binary it writes the timeline, painting-session.json (for `polyvox replay FILE
// --fps 90`), and every frame's times, painting-session-frames-{adaptive,pinned}.csv.
// POLYVOX_BENCH_SESSION_FRAMES=N replays only the first N frames (a quick look).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "bench_context.h"
#include "painting_timeline.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/input/input_script.h"
#include "polyvox/interchange/session.h"
#include "polyvox/render/resolution_scale.h"

namespace pv {
namespace {

constexpr int kEyeWidth = 540, kEyeHeight = 300;
constexpr float kHalfIpd = 0.032f;  // m
constexpr int kHeadsetHz = 90;      // the reference headset's (HTC Vive) refresh rate

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// Eye `eye` (0 left) of the head, side by side in a (2 * kEyeWidth) x kEyeHeight target.
gl::EyeView eye_view(const input::InputFrame& f, int eye) {
    input::Pose p = f.head;
    p.position += p.orientation * glm::vec3(eye == 0 ? -kHalfIpd : kHalfIpd, 0.0f, 0.0f);
    gl::EyeView v;
    v.view = glm::inverse(input::to_matrix(p));
    v.projection = glm::perspective(1.0f, float(kEyeWidth) / float(kEyeHeight), 0.05f, 1000.0f);
    v.x = eye * kEyeWidth;
    v.width = kEyeWidth;
    v.height = kEyeHeight;
    return v;
}

// The tick is split into the Engine's part (MainLoop::step: controls, commands, kernels; its
// FrameReport::engine_ms) and the rest of PaintingSession::frame (the menu: its panel texture,
// the laser, the trackpads).
struct FrameTimes {
    double engine = 0, menu = 0, upload = 0, render = 0;
    double total() const { return engine + menu + upload + render; }
};

// Nearest rank: the smallest value with at least p % of the values at or below it.
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t rank = size_t(std::ceil(p / 100.0 * double(v.size())));
    return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

// adaptive:1 renders as the headset does (render::ResolutionController at the 90 Hz budget, its
// scale reported as it settles); adaptive:0 pins the full scale, so that runs compare pixel for
// pixel with each other.
void BM_PaintingSession(benchmark::State& st) {
    const bool adaptive = st.range(0) != 0;
    const bench::PaintingTimeline script = bench::painting_timeline();
    const std::filesystem::path file =
        std::filesystem::path(POLYVOX_BENCH_OUTPUT_DIR) / "painting-session.json";
    std::ofstream(file, std::ios::binary) << script.json;
    const input::InputTimeline timeline = input::InputTimeline::parse(script.json, file.string());
    int frames = script.frames;
    if (const char* n = std::getenv("POLYVOX_BENCH_SESSION_FRAMES"))
        frames = std::clamp(std::atoi(n), 1, frames);

    const std::filesystem::path docs = std::filesystem::temp_directory_path() / "polyvox_bench_session";
    std::filesystem::create_directories(docs);
    gl::HeadlessGl gl;
    interchange::PaintingSessionDesc desc;
    desc.documents = docs;
    desc.settings_path = docs / "settings.json";  // the defaults, whatever this machine's user has
    desc.recovery = false;
    desc.autosave_s = 0.0;
    interchange::PaintingSession session(desc);
    bench::name_device(session.runtime());
    benchmark::AddCustomContext("load_average_at_start", load_average());
    gl::OffscreenTarget target(2 * kEyeWidth, kEyeHeight);
    if (adaptive)
        session.renderer().set_resolution_policy(
            render::parse_resolution_scale("auto", render::frame_budget_ms(kHeadsetHz)));
    session.upload();  // the first, whole-buffer upload belongs to the start, not to a frame

    const size_t count = size_t(frames);
    std::vector<FrameTimes> times(count);
    std::vector<interchange::FrameReport> reports(count);
    std::vector<size_t> layers_after(count);
    std::vector<std::string> tool_after(count);
    std::vector<std::optional<LayerId>> selected_after(count);
    std::vector<float> scale_at(count);
    size_t segments = 0;
    for (auto _ : st) {
        for (int f = 0; f < frames; ++f) {
            // run_frames's sequence, with a clock read between its steps.
            input::InputFrame in = timeline.sample(f / bench::kTimelineFps);
            in.frame = uint64_t(f);
            in.time_ns = int64_t(1e9 * f / bench::kTimelineFps);
            const Clock::time_point t0 = Clock::now();
            reports[size_t(f)] = session.frame(in, float(1.0 / bench::kTimelineFps));
            const Clock::time_point t1 = Clock::now();
            session.upload();
            const Clock::time_point t2 = Clock::now();
            target.bind();
            for (int eye = 0; eye < 2; ++eye) session.draw_eye(eye_view(in, eye), eye == 0);
            scale_at[size_t(f)] = session.renderer().resolution_scale();
            session.end_frame();
            glFinish();
            const Clock::time_point t3 = Clock::now();
            const double tick = ms_between(t0, t1), engine = std::min(tick, reports[size_t(f)].engine_ms);
            times[size_t(f)] = {engine, tick - engine, ms_between(t1, t2), ms_between(t2, t3)};
            segments += reports[size_t(f)].segments;
            layers_after[size_t(f)] = session.engine().layers().size();
            tool_after[size_t(f)] = session.engine().brush().tool;
            selected_after[size_t(f)] = session.engine().selected();
        }
    }
    benchmark::AddCustomContext("load_average_at_end", load_average());

    std::vector<double> total, engine, menu, upload, render;
    std::ofstream csv(
        std::filesystem::path(POLYVOX_BENCH_OUTPUT_DIR) /
        (adaptive ? "painting-session-frames-adaptive.csv" : "painting-session-frames-pinned.csv"));
    csv << "frame,total_ms,engine_ms,menu_ms,upload_ms,render_ms,segments,scale\n";
    for (size_t f = 0; f < count; ++f) {
        const FrameTimes& t = times[f];
        total.push_back(t.total());
        engine.push_back(t.engine);
        menu.push_back(t.menu);
        upload.push_back(t.upload);
        render.push_back(t.render);
        csv << f << ',' << t.total() << ',' << t.engine << ',' << t.menu << ',' << t.upload << ',' << t.render
            << ',' << reports[f].segments << ',' << scale_at[f] << '\n';
    }

    // The timeline must have done what it says, or the figures describe another session.
    std::string wrong;
    size_t errors = 0;
    for (const interchange::FrameReport& r : reports) errors += r.errors.size();
    for (const bench::TimelineEvent& e : script.events) {
        if (e.frame >= frames) continue;
        const size_t f = size_t(e.frame);
        if (e.kind == bench::TimelineEvent::kUndo && reports[f].commands == 0) wrong = "the undo did not run";
        if (e.kind == bench::TimelineEvent::kNewLayer && layers_after[f] != 2) wrong = "no second layer";
        if (e.kind == bench::TimelineEvent::kSelectLayer &&
            selected_after[f] != session.engine().layers().front().id)
            wrong = "the first layer was not selected";
        if (e.kind == bench::TimelineEvent::kSetTool && tool_after[f] != e.what)
            wrong = "no " + e.what + " tool";
        if (e.kind == bench::TimelineEvent::kFirstUseOfTool && reports[f].segments == 0)
            wrong = "the first " + e.what + " stroke painted nothing";
    }
    if (errors)
        wrong = std::to_string(errors) + " command errors, the first: " + [&] {
            for (const interchange::FrameReport& r : reports)
                if (!r.errors.empty()) return r.errors.front();
            return std::string();
        }();
    if (!wrong.empty()) {
        st.SkipWithError(("the painting timeline went wrong: " + wrong).c_str());
        return;
    }

    for (auto [name, v] : {std::pair{"frame", &total},
                           {"engine", &engine},
                           {"menu", &menu},
                           {"upload", &upload},
                           {"render", &render}}) {
        for (double p : {50.0, 90.0, 99.0})
            st.counters[std::string(name) + "_p" + std::to_string(int(p)) + "_ms"] = percentile(*v, p);
    }
    const size_t worst = size_t(std::max_element(total.begin(), total.end()) - total.begin());
    st.counters["worst_ms"] = total[worst];
    st.counters["worst_frame"] = double(worst);
    st.counters["worst_engine_ms"] = times[worst].engine;
    st.counters["worst_menu_ms"] = times[worst].menu;
    st.counters["worst_upload_ms"] = times[worst].upload;
    st.counters["worst_render_ms"] = times[worst].render;
    st.counters["frames"] = double(frames);
    st.counters["frames_over_100ms"] =
        double(std::count_if(total.begin(), total.end(), [](double t) { return t > 100.0; }));
    st.counters["segments"] = double(segments);
    // The scale the frames were drawn at: the smallest, and the median (where it settled).
    st.counters["scale_min"] = double(*std::min_element(scale_at.begin(), scale_at.end()));
    st.counters["scale_p50"] = percentile(std::vector<double>(scale_at.begin(), scale_at.end()), 50.0);
    st.counters["strokes"] = double(script.strokes);

    // The frames of single events, and what was slowest, for the reader of the figures.
    std::vector<std::string> label(count);
    double first_use = 0.0;
    for (const bench::TimelineEvent& e : script.events) {
        if (e.frame >= frames) continue;
        const FrameTimes& t = times[size_t(e.frame)];
        label[size_t(e.frame)] = std::string(bench::to_string(e.kind)) + " " + e.what;
        if (e.kind == bench::TimelineEvent::kUndo) {
            st.counters["undo_ms"] = t.total();
            st.counters["undo_engine_ms"] = t.engine;
        }
        if (e.kind == bench::TimelineEvent::kNewLayer) st.counters["new_layer_ms"] = t.total();
        if (e.kind == bench::TimelineEvent::kSelectLayer) st.counters["select_layer_ms"] = t.total();
        if (e.kind == bench::TimelineEvent::kFirstUseOfTool) first_use = std::max(first_use, t.total());
    }
    st.counters["first_tool_use_ms"] = first_use;
    std::vector<size_t> order(count);
    for (size_t f = 0; f < order.size(); ++f) order[f] = f;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return total[a] > total[b]; });
    std::ostringstream slow;
    slow << "bench_painting_session: the slowest frames (engine + menu + upload + render ms, segments):\n";
    for (size_t k = 0; k < std::min<size_t>(8, order.size()); ++k) {
        const size_t f = order[k];
        char line[200];
        std::snprintf(line, sizeof line, "  frame %5zu  %8.1f = %7.1f + %6.1f + %6.1f + %6.1f  %3zu  %s\n", f,
                      total[f], times[f].engine, times[f].menu, times[f].upload, times[f].render,
                      reports[f].segments, label[f].c_str());
        slow << line;
    }
    std::fputs(slow.str().c_str(), stderr);
}
BENCHMARK(BM_PaintingSession)
    ->ArgName("adaptive")
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace pv

BENCHMARK_MAIN();
