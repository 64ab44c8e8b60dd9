// simulate_xr_mode.cpp — `polyvox --simulate-xr`: the headset simulator in a desktop window, for
// trying the XR controls without a headset. The desktop simulator's input (mouse and keyboard as
// a headset and two controllers) is the frame source, the window the presenter. It
// ends when the artist quits (Esc or the window's close button, as the painting session allows),
// after --frames, or at the frame after a stop signal (SIGTERM, SIGINT, SIGHUP).
#include "session_modes.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <chrono>

#include "desktop_events.h"
#include "frame_sources.h"
#include "polyvox/gl/eye_target.h"
#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/gl/window_gl.h"
#include "polyvox/input/desktop_simulator.h"
#include "polyvox/input/key_hold.h"
#include "polyvox/interchange/frame_loop.h"
#include "polyvox/render/resolution_scale.h"
#include "start_clock.h"
#include "stop_signals.h"

namespace pv::app {
namespace {

using Clock = std::chrono::steady_clock;

class SimulatedXrFrames final : public interchange::FrameSource, public interchange::Presenter {
public:
    SimulatedXrFrames(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world,
                      Autosave& autosave)
        : o_(o),
          window_(window),
          world_(world),
          autosave_(autosave),
          log_(o.input_log),
          events_(window.handle()) {}

    std::optional<interchange::FrameStart> begin_frame() override {
        if (stop_requested()) {
            stopped_ = true;
            say("polyvox: " + signal_name(stop_signal()) + " received; stopping after " +
                std::to_string(frames_done_) + " frames");
            return std::nullopt;
        }
        if (o_.frames > 0 && frames_done_ >= o_.frames) return std::nullopt;
        window_.poll_events();
        // Every press and release since the last frame, with its time (desktop_events.h).
        bool esc = false;
        for (const DesktopEvent& e : events_.take()) {
            const int code = e.kind == DesktopEvent::Kind::kButton ? kMouseKeys + e.code : e.code;
            if (e.kind != DesktopEvent::Kind::kKey && e.kind != DesktopEvent::Kind::kButton) continue;
            if (e.down)
                keys_.press(code, e.time);
            else
                keys_.release(code, e.time);
            esc = esc ||
                  (e.kind == DesktopEvent::Kind::kKey && e.code == GLFW_KEY_ESCAPE && e.down && !e.repeat);
        }
        // Esc or the close button: the session says whether it may quit now; otherwise it asks,
        // and quit_confirmed() turns true once the artist chooses to.
        const bool quit_asked = window_.should_close() || esc;
        if (quit_asked) {
            glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
            if (world_.ask_to_quit()) return std::nullopt;
        }
        if (world_.quit_confirmed()) return std::nullopt;
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        interchange::FrameStart f;
        f.input = sim_.update(controls(), dt);
        keys_.next_frame(glfwGetTime());
        f.dt_s = float(dt);
        window_.framebuffer_size(width_, height_);
        f.render = width_ > 0 && height_ > 0;  // minimised: tick, draw nothing
        return f;
    }

    int eye_count() const override { return 1; }

    gl::EyeView bind_eye(const interchange::FrameStart& f, int) override {
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
        return head_view(f.input, width_, height_, f.clip);
    }

    void finish_eye(const interchange::FrameStart&, int) override {
        if (o_.eye_shots.empty()) return;
        shot_ = gl::read_framebuffer_rgba(0, width_, height_);
        shot_w_ = width_;
        shot_h_ = height_;
    }

    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        for (const std::string& e : report.errors) say("polyvox: " + e);
        window_.swap_buffers();
        show_scale();
        log_.write(f.input, "simulate-xr");
        ++frames_done_;
        if (frames_done_ == 1) say(first_frame_line());
        autosave_.after_frame(report, static_cast<uint64_t>(frames_done_));
    }

    int frames_done() const { return frames_done_; }
    bool stopped() const { return stopped_; }
    void write_shot() const {
        if (o_.eye_shots.empty() || shot_.empty()) return;
        gl::write_png_rgba8(o_.eye_shots + "-desktop.png", shot_w_, shot_h_, shot_, true);
        say("polyvox: wrote " + o_.eye_shots + "-desktop.png");
    }

private:
    static constexpr int kMouseKeys = 1000;  // mouse button b is key kMouseKeys + b in keys_

    // This frame's controls: a key or button pressed at any moment of the frame counts (a tap is
    // never lost), and the movement keys say how long they were held.
    input::DesktopControls controls() const {
        using C = input::DesktopControls;
        struct Move {
            bool C::*on;
            double C::*held;
            int key;
        };
        static constexpr Move kMoves[] = {
            {&C::forward, &C::forward_s, GLFW_KEY_W}, {&C::back, &C::back_s, GLFW_KEY_S},
            {&C::left, &C::left_s, GLFW_KEY_A},       {&C::right, &C::right_s, GLFW_KEY_D},
            {&C::down, &C::down_s, GLFW_KEY_Q},       {&C::up, &C::up_s, GLFW_KEY_E},
        };
        struct Button {
            bool C::*on;
            int key;
        };
        static constexpr Button kButtons[] = {
            {&C::trigger, kMouseKeys + GLFW_MOUSE_BUTTON_LEFT},
            {&C::pad_up, GLFW_KEY_UP},
            {&C::pad_down, GLFW_KEY_DOWN},
            {&C::pad_left, GLFW_KEY_LEFT},
            {&C::pad_right, GLFW_KEY_RIGHT},
            {&C::pad_click, GLFW_KEY_SPACE},
            {&C::grip, GLFW_KEY_G},
            {&C::menu, GLFW_KEY_M},
        };
        const double now = glfwGetTime();
        C c;
        c.held_known = true;
        for (const Move& m : kMoves) {
            c.*m.on = keys_.active(m.key);
            c.*m.held = keys_.held_s(m.key, now);
        }
        for (const Button& b : kButtons) c.*b.on = keys_.active(b.key);
        c.look = keys_.down(kMouseKeys + GLFW_MOUSE_BUTTON_RIGHT);
        glfwGetCursorPos(window_.handle(), &c.cursor_x, &c.cursor_y);
        return c;
    }

    // The trace's scale in the title bar, set when it changes.
    void show_scale() {
        const render::Renderer& r = world_.renderer();
        std::string title = "PolyVox (simulated XR) - " +
                            render::describe_scale(r.resolution_scale(), r.resolution().adapting());
        if (title == title_) return;
        glfwSetWindowTitle(window_.handle(), title.c_str());
        title_ = std::move(title);
    }

    const SessionOptions& o_;
    gl::WindowGl& window_;
    interchange::PaintingSession& world_;
    Autosave& autosave_;
    InputLog log_;
    DesktopEvents events_;
    input::KeyHold keys_;
    input::DesktopSimulator sim_;
    std::string title_;
    Clock::time_point last_ = Clock::now();
    int width_ = 0, height_ = 0;
    int frames_done_ = 0;
    bool stopped_ = false;
    std::vector<uint8_t> shot_;
    int shot_w_ = 0, shot_h_ = 0;
};

}  // namespace

int run_simulated_xr(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world,
                     Autosave& autosave) {
    say("polyvox: desktop simulator: WASD/QE move, right-drag look, left button trigger, arrows/Space "
        "trackpad, "
        "G grip, M menu, Esc quits");
    SimulatedXrFrames frames(o, window, world, autosave);
    interchange::run_frames(frames, frames, world);
    if (frames.stopped()) autosave.save_now();
    frames.write_shot();
    say("polyvox: simulated XR session ended after " + std::to_string(frames.frames_done()) + " frames");
    return 0;
}

}  // namespace pv::app
