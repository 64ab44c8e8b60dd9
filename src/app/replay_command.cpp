// replay_command.cpp — `polyvox replay`: a stroke script through the Engine (script_replay.cpp),
// or an input timeline through the same frame loop as the headset and the window, headless, into
// an off-screen target. A stop signal (SIGTERM, SIGINT, SIGHUP) ends a timeline at the next frame;
// the recovery file and the outputs asked for are written, and the exit status is 128 + the signal.
#include "session_modes.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "frame_sources.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/input/input_script.h"
#include "polyvox/interchange/frame_loop.h"
#include "polyvox/interchange/scene_io.h"
#include "script_replay.h"
#include "stop_signals.h"

namespace pv::app {
namespace {

class TimelineFrames final : public interchange::FrameSource, public interchange::Presenter {
public:
    TimelineFrames(const input::InputTimeline& timeline, double fps, int frames, int width, int height,
                   const std::string& input_log, Autosave& autosave)
        : timeline_(timeline),
          fps_(fps),
          frames_(frames),
          target_(width, height),
          log_(input_log),
          autosave_(autosave) {}

    std::optional<interchange::FrameStart> begin_frame() override {
        if (stop_requested()) {
            stopped_ = true;
            say("polyvox: " + signal_name(stop_signal()) + " received; stopping after " +
                std::to_string(next_) + " frames");
            return std::nullopt;
        }
        if (next_ >= frames_) return std::nullopt;
        interchange::FrameStart f;
        f.input = timeline_.sample(next_ / fps_);
        f.input.frame = static_cast<uint64_t>(next_);
        f.input.time_ns = static_cast<int64_t>(1e9 * next_ / fps_);
        f.dt_s = float(1.0 / fps_);
        ++next_;
        return f;
    }
    int eye_count() const override { return 1; }
    gl::EyeView bind_eye(const interchange::FrameStart& f, int) override {
        target_.bind();
        return head_view(f.input, target_.width(), target_.height());
    }
    void finish_eye(const interchange::FrameStart&, int) override {}
    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        for (const std::string& e : report.errors) say("polyvox: " + e);
        log_.write(f.input, "scripted");
        autosave_.after_frame(f.dt_s, static_cast<uint64_t>(next_));  // next_: the frames ticked
    }
    const gl::OffscreenTarget& target() const { return target_; }
    int frames_done() const { return next_; }
    bool stopped() const { return stopped_; }

private:
    const input::InputTimeline& timeline_;
    double fps_;
    int frames_;
    int next_ = 0;
    gl::OffscreenTarget target_;
    InputLog log_;
    Autosave& autosave_;
    bool stopped_ = false;
};

}  // namespace

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "replay", "Replay a stroke script (docs/replay.md) or an input timeline (docs/xr.md) headless");
    cmd->add_option("script", o.timeline, "Stroke script or input timeline (JSON)")->required();
    cmd->add_option("--frames", o.frames, "Timeline: frames to run (default: its length)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--fps", o.fps, "Timeline: frames per second of timeline time")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--input-log", o.input_log,
                    "Timeline: write each frame's input (JSON lines) to this file");
    cmd->add_option("--png", o.png, "Write a PNG of the painting (a timeline: seen from the scripted head)");
    cmd->add_option("--camera", o.camera, "EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES] for --png (default: framed)");
    cmd->add_option("--voxels", o.voxels, "Write every filled voxel as CSV (layer,i,j,k,r,g,b,a)");
    cmd->add_option("--out", o.out, "Save the painting as a scene file (.pvox)");
    cmd->add_option("--scene", o.scene,
                    "Timeline: the stroke script or .pvox to start from (default: an empty canvas)");
    cmd->add_option("--size", o.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--cl-device", o.cl_device, "OpenCL device (as for --info)");
    cmd->add_option("--documents", o.documents,
                    "Timeline: folder for the recovery file (default: ~/PolyVox)");
    cmd->add_option("--autosave", o.autosave_s,
                    "Timeline: seconds of timeline time between autosaves of the recovery file (0: never)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    return cmd;
}

int run_replay_command(const ReplayOptions& o) {
    const StopSignals signals;
    if (is_stroke_script(o.timeline)) {
        ScriptReplayOptions s;
        s.script = o.timeline;
        s.voxels = o.voxels;
        s.png = o.png;
        s.camera = o.camera;
        s.size = o.size;
        s.out = o.out;
        s.cl_device = o.cl_device;
        // A stroke script runs to its end (its commands are not frames); a signal on the way then
        // ends polyvox with the outputs written.
        const int rc = run_script_replay(s);
        if (!stop_requested()) return rc;
        say("polyvox: " + signal_name(stop_signal()) +
            " received during the script; its outputs are written; "
            "exit status " +
            std::to_string(signal_exit_status(stop_signal())));
        return signal_exit_status(stop_signal());
    }
    const input::InputTimeline timeline = input::InputTimeline::load(o.timeline);
    int w = 640, h = 480;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw std::invalid_argument("--size must be WxH, not \"" + o.size + "\"");
    gl::HeadlessGl gl;
    const std::unique_ptr<interchange::PaintingSession> world =
        make_session(o.scene, o.cl_device, false, o.documents);
    Autosave autosave(*world, o.autosave_s);
    const int frames = o.frames > 0 ? o.frames : int(timeline.duration() * o.fps) + 1;
    TimelineFrames source(timeline, o.fps, frames, w, h, o.input_log, autosave);
    const size_t segments = interchange::run_frames(source, source, *world).segments;
    // A signal after the last frame still writes the recovery file before the outputs.
    if (source.stopped() || (stop_requested() && world->dirty())) autosave.save_now();
    if (!o.png.empty()) gl::write_png_rgba8(o.png, w, h, source.target().read_rgba(), true);
    write_voxels(*world, o.voxels);
    if (!o.out.empty()) {
        interchange::save_engine_scene(world->engine(), o.out);
        say("polyvox: wrote " + o.out);
    }
    say("polyvox: replayed " + std::to_string(source.frames_done()) + " frames of " + o.timeline + " (" +
        std::to_string(segments) + " segments painted)" + (o.png.empty() ? "" : "; wrote " + o.png));
    if (!stop_requested()) return 0;
    const int rc = signal_exit_status(stop_signal());
    say("polyvox: stopped by " + signal_name(stop_signal()) + "; exit status " + std::to_string(rc));
    return rc;
}

}  // namespace pv::app
