// replay_command.cpp — `polyvox replay`: a stroke script through the Engine (script_replay.cpp),
// or an input timeline through the same frame loop as the headset and the window, headless, into
// an off-screen target. A stop signal (SIGTERM, SIGINT, SIGHUP) ends a timeline at the next frame;
// the recovery file and the outputs asked for are written, and the exit status is 128 + the signal.
// Every output is checked before the run and written on its own after it (docs/replay.md,
// "Outputs"); a timeline keeps a recovery file only in a --documents folder.
#include "session_modes.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli_numbers.h"
#include "frame_sources.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/input/input_script.h"
#include "polyvox/interchange/frame_loop.h"
#include "polyvox/interchange/replay.h"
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
        return head_view(f.input, target_.width(), target_.height(), f.clip);
    }
    void finish_eye(const interchange::FrameStart&, int) override {}
    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        for (const std::string& e : report.errors) say("polyvox: " + e);
        log_.write(f.input, "scripted");
        autosave_.after_frame(report, static_cast<uint64_t>(next_));  // next_: the frames ticked
    }
    const gl::OffscreenTarget& target() const { return target_; }
    bool log_failed() const { return log_.failed(); }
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

// The values this command reads, checked before any work (docs/replay.md): a bad one is refused
// with nothing read, painted or written.
void check_values(const ReplayOptions& o) {
    check_number(o.fps, "--fps", kMinFps, kMaxFps);
    check_integer(o.frames, "--frames", 0, kMaxReplayFrames);
    parse_image_size(o.size, "--size");
    if (!o.camera.empty()) parse_camera(o.camera, "--camera");
}

}  // namespace

int run_replay_command(const ReplayOptions& o) {
    const StopSignals signals;
    check_values(o);
    if (interchange::replay_file_kind(o.timeline) == interchange::ReplayFileKind::kStrokeScript) {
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
    const ImageSize size = parse_image_size(o.size, "--size");
    const int w = size.width, h = size.height;
    check_outputs({{"--png", o.png}, {"--voxels", o.voxels}, {"--out", o.out}, {"--input-log", o.input_log}});
    std::error_code ec;
    if (!o.documents.empty() && std::filesystem::exists(o.documents, ec) &&
        !std::filesystem::is_directory(o.documents, ec))
        throw std::invalid_argument(o.documents + ": --documents names a file, not a folder");
    gl::HeadlessGl gl;
    // The user's own recovery file (~/PolyVox/recovery.pvox, perhaps waiting to be restored) is
    // never read, moved aside or overwritten by a replay: only a folder it is given holds one.
    const std::unique_ptr<interchange::PaintingSession> world =
        make_session(o.scene, o.cl_device, false, o.documents, o.autosave_s, !o.documents.empty());
    Autosave autosave(*world);
    const int frames = o.frames > 0 ? o.frames : timeline_frames(timeline.duration(), o.fps);
    TimelineFrames source(timeline, o.fps, frames, w, h, o.input_log, autosave);
    const size_t segments = interchange::run_frames(source, source, *world).segments;
    // A signal after the last frame still writes the recovery file before the outputs.
    const bool signalled = source.stopped() || (stop_requested() && world->dirty());
    bool recovery_written = !signalled || autosave.save_now();
    // Each output on its own: one that fails is reported, and the others are still written.
    int failed = source.log_failed() ? 1 : 0;
    const bool png_written = !o.png.empty() && write_output("--png", [&] {
        gl::write_png_rgba8(o.png, w, h, source.target().read_rgba(), true);
    });
    if (!o.png.empty() && !png_written) ++failed;
    if (!o.voxels.empty() && !write_output("--voxels", [&] { write_voxels(*world, o.voxels); })) ++failed;
    const bool out_written = !o.out.empty() && write_output("--out", [&] {
        interchange::save_engine_scene(world->engine(), o.out);
        say("polyvox: wrote " + o.out);
    });
    if (!o.out.empty() && !out_written) ++failed;
    say("polyvox: replayed " + std::to_string(source.frames_done()) + " frames of " + o.timeline + " (" +
        std::to_string(segments) + " segments painted)" + (png_written ? "; wrote " + o.png : ""));
    // A signal while the outputs were written: the recovery file is named as for any signal.
    if (!signalled)
        recovery_written =
            stop_requested() ? autosave.save_now() : autosave.save_at_end(out_written ? o.out : "");
    if (!recovery_written) ++failed;
    if (stop_requested()) {
        const int rc = signal_exit_status(stop_signal());
        say("polyvox: stopped by " + signal_name(stop_signal()) + "; exit status " + std::to_string(rc));
        return rc;
    }
    if (failed == 0) return 0;
    std::cerr << "polyvox: " << failed << (failed == 1 ? " file" : " files")
              << " asked for could not be written (see above); exit status 1" << std::endl;
    return 1;
}

}  // namespace pv::app
