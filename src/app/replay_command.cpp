// replay_command.cpp — `polyvox replay`: a stroke script through the Engine (script_replay.cpp),
// or an input timeline through the same frame loop as the headset and the window, headless, into
// an off-screen target.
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

namespace pv::app {
namespace {

class TimelineFrames final : public interchange::FrameSource, public interchange::Presenter {
public:
    TimelineFrames(const input::InputTimeline& timeline, double fps, int frames, int width, int height,
                   const std::string& input_log)
        : timeline_(timeline), fps_(fps), frames_(frames), target_(width, height), log_(input_log) {}

    std::optional<interchange::FrameStart> begin_frame() override {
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
    }
    const gl::OffscreenTarget& target() const { return target_; }

private:
    const input::InputTimeline& timeline_;
    double fps_;
    int frames_;
    int next_ = 0;
    gl::OffscreenTarget target_;
    InputLog log_;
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
    return cmd;
}

int run_replay_command(const ReplayOptions& o) {
    if (is_stroke_script(o.timeline)) {
        ScriptReplayOptions s;
        s.script = o.timeline;
        s.voxels = o.voxels;
        s.png = o.png;
        s.camera = o.camera;
        s.size = o.size;
        s.out = o.out;
        s.cl_device = o.cl_device;
        return run_script_replay(s);
    }
    const input::InputTimeline timeline = input::InputTimeline::load(o.timeline);
    int w = 640, h = 480;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw std::invalid_argument("--size must be WxH, not \"" + o.size + "\"");
    gl::HeadlessGl gl;
    const std::unique_ptr<interchange::PaintingSession> world = make_session(o.scene, o.cl_device, false);
    const int frames = o.frames > 0 ? o.frames : int(timeline.duration() * o.fps) + 1;
    TimelineFrames source(timeline, o.fps, frames, w, h, o.input_log);
    const size_t segments = interchange::run_frames(source, source, *world).segments;
    if (!o.png.empty()) gl::write_png_rgba8(o.png, w, h, source.target().read_rgba(), true);
    write_voxels(*world, o.voxels);
    if (!o.out.empty()) interchange::save_engine_scene(world->engine(), o.out);
    say("polyvox: replayed " + std::to_string(frames) + " frames of " + o.timeline + " (" +
        std::to_string(segments) + " segments painted)" + (o.png.empty() ? "" : "; wrote " + o.png));
    return 0;
}

}  // namespace pv::app
