// xr_mode.cpp — PolyVox in the headset: the OpenXR session as a frame source and presenter for
// run_frames, with a mirror window showing the left eye, and the outer loop that builds a new
// session after the runtime loses one (the painting session lives outside it and is kept).
#include "session_modes.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "frame_sources.h"
#include "polyvox/gl/eye_target.h"
#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/gl/window_gl.h"
#include "polyvox/interchange/frame_loop.h"
#include "polyvox/xr/xr_session.h"

namespace pv::app {
namespace {

using Clock = std::chrono::steady_clock;

// The last frame's eye images, for --eye-shots; kept across rebuilt sessions.
struct EyeShots {
    std::array<std::vector<uint8_t>, 2> rgba;
    int width = 0, height = 0;

    void write(const std::string& prefix) const {
        if (prefix.empty()) return;
        if (rgba[0].empty()) throw std::runtime_error("--eye-shots: no frame was rendered");
        for (int e = 0; e < 2; ++e) {
            const std::string path = prefix + (e == 0 ? "-left.png" : "-right.png");
            gl::write_png_rgba8(path, width, height, rgba[e], true);
            say("polyvox: wrote " + path);
        }
    }
};

class XrFrames final : public interchange::FrameSource, public interchange::Presenter {
public:
    XrFrames(const SessionOptions& o, gl::WindowGl& window, xr::XrSessionRunner& xr,
             interchange::PaintingSession& world, InputLog& log, EyeShots& shots, int& frames_done,
             bool& quit)
        : o_(o),
          window_(window),
          xr_(xr),
          world_(world),
          log_(log),
          shots_(shots),
          frames_done_(frames_done),
          quit_(quit) {}

    std::optional<interchange::FrameStart> begin_frame() override {
        const auto t_start = Clock::now();
        while (true) {
            window_.poll_events();
            if (window_.should_close() && !quit_) {
                quit_ = true;
                xr_.request_quit();
            }
            xr_.poll_events();
            if (xr_.exit_pending() || xr_.rebuild_pending()) return std::nullopt;
            const auto now = Clock::now();
            if (t_quit_ && now - *t_quit_ > std::chrono::seconds(15))
                throw std::runtime_error(
                    "the OpenXR runtime did not end the session within 15 s of the exit request");
            if (!xr_.running()) {
                if (!t_quit_ && frames_done_ == 0 && now - t_start > std::chrono::seconds(60))
                    throw std::runtime_error("the OpenXR session did not become READY within 60 s");
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            interchange::FrameStart f;
            const xr::FrameBegin begun = xr_.begin_frame(f.input);
            if (!begun.ran) continue;
            f.render = begun.should_render;
            f.dt_s = std::chrono::duration<float>(now - last_frame_).count();
            last_frame_ = now;
            return f;
        }
    }

    int eye_count() const override { return 2; }

    gl::EyeView bind_eye(const interchange::FrameStart&, int eye) override {
        const xr::EyeImage image = xr_.acquire_eye(eye);
        target_.bind(image.colour_texture, image.depth_texture, image.width, image.height);
        width_ = image.width;
        height_ = image.height;
        gl::EyeView view;
        view.view = image.view;
        view.projection = image.projection;
        view.width = image.width;
        view.height = image.height;
        return view;
    }

    void finish_eye(const interchange::FrameStart&, int eye) override {
        if (!o_.eye_shots.empty()) {
            shots_.rgba[eye] = gl::read_framebuffer_rgba(target_.framebuffer(), width_, height_);
            shots_.width = width_;
            shots_.height = height_;
        }
        if (eye == 0) {  // the mirror window shows the left eye
            int ww = 0, wh = 0;
            window_.framebuffer_size(ww, wh);
            PV_CHECK_GL(glBlitNamedFramebuffer(target_.framebuffer(), 0, 0, 0, width_, height_, 0, 0, ww, wh,
                                               GL_COLOR_BUFFER_BIT, GL_LINEAR));
        }
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
        xr_.release_eye(eye);
    }

    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        if (report.stroke_began) xr_.haptic_pulse(world_.painting_hand(), 0.5f, 0.05f);
        for (const std::string& e : report.errors) say("polyvox: " + e);
        if (xr_.end_frame()) window_.swap_buffers();
        log_.write(f.input, xr::state_name(xr_.state().state()));
        ++frames_done_;
        if (o_.frames > 0 && frames_done_ >= o_.frames && !quit_) {
            quit_ = true;
            t_quit_ = Clock::now();
            say("polyvox: " + std::to_string(frames_done_) + " frames done; ending the session");
            xr_.request_quit();
        }
    }

private:
    const SessionOptions& o_;
    gl::WindowGl& window_;
    xr::XrSessionRunner& xr_;
    interchange::PaintingSession& world_;
    InputLog& log_;
    EyeShots& shots_;
    int& frames_done_;
    bool& quit_;
    gl::EyeTarget target_;
    int width_ = 0, height_ = 0;
    Clock::time_point last_frame_ = Clock::now();
    std::optional<Clock::time_point> t_quit_;
};

}  // namespace

int run_xr(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world) {
    glfwSwapInterval(0);  // the runtime paces frames; the mirror must not add a vsync wait
    const xr::GlxContext glx = xr::glx_context_from_glfw(window.handle(), 4, 5);
    InputLog log(o.input_log);
    int frames_done = 0;
    bool quit = false;
    int builds = 0;
    EyeShots shots;

    while (true) {
        xr::XrSessionDesc desc;
        desc.max_eye_width = o.eye_width;
        desc.log = [](const std::string& line) { say("[xr] " + line); };
        ++builds;
        auto xr = std::make_unique<xr::XrSessionRunner>(glx, desc);
        say("polyvox: OpenXR session on " + xr->summary());
        if (quit) xr->request_quit();
        {
            XrFrames frames(o, window, *xr, world, log, shots, frames_done, quit);
            interchange::run_frames(frames, frames, world);
        }
        const bool rebuild = xr->rebuild_pending() && !quit;
        say("polyvox: session states " + xr->state().history());
        xr.reset();
        if (!rebuild) break;
        if (builds >= 5) throw std::runtime_error("the OpenXR session was lost 5 times; giving up");
        say("polyvox: the OpenXR session was lost; the painting is kept, building a new session in 1 s");
        std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    shots.write(o.eye_shots);
    say("polyvox: clean exit after " + std::to_string(frames_done) + " frames");
    return 0;
}

}  // namespace pv::app
