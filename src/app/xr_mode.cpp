// xr_mode.cpp — PolyVox in the headset: the OpenXR session as a frame source and presenter for
// run_frames, with a mirror window showing the left eye, and the outer loop that builds a new
// session after the runtime loses one (the painting session lives outside it and is kept).
//
// Lost work (issue 14, docs/xr.md "When things go wrong"): any XrError from a frame call, and
// LOSS_PENDING or an instance-loss-pending event, is the session's loss. The recovery file is
// written at once and the painting kept; a new session is tried once a second, kRebuildTries
// times, after which polyvox ends with the outputs written (kExitRuntimeLost). A stop signal ends
// frames at once; the session is ended within kSignalEndBound, without the runtime if need be.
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
#include "polyvox/render/resolution_scale.h"
#include "polyvox/xr/xr_check.h"
#include "polyvox/xr/xr_session.h"
#include "start_clock.h"
#include "stop_signals.h"

namespace pv::app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kRebuildTries = 10;                              // one a second after a loss
constexpr auto kSignalEndBound = std::chrono::seconds(2);      // for the runtime to end the session
constexpr auto kReadyBound = std::chrono::seconds(60);         // the first session's READY
constexpr auto kRebuiltReadyBound = std::chrono::seconds(10);  // a rebuilt one's: else a failed try

// The last frame's eye images, for --eye-shots; kept across rebuilt sessions.
struct EyeShots {
    std::array<std::vector<uint8_t>, 2> rgba;
    int width = 0, height = 0;

    // `required`: no image is an error (a normal end); after a signal or a loss it is only said.
    void write(const std::string& prefix, bool required) const {
        if (prefix.empty()) return;
        if (rgba[0].empty()) {
            if (required) throw std::runtime_error("--eye-shots: no frame was rendered");
            say("polyvox: --eye-shots: no frame was rendered; no eye images written");
            return;
        }
        for (int e = 0; e < 2; ++e) {
            const std::string path = prefix + (e == 0 ? "-left.png" : "-right.png");
            gl::write_png_rgba8(path, width, height, rgba[e], true);
            say("polyvox: wrote " + path);
        }
    }
};

// How a session's frames ended.
enum class XrEnd { kDone, kStopSignal, kLost };

// Shared by every session of one run (they outlive a lost one).
struct XrRun {
    int frames_done = 0;
    bool quit = false;  // --frames reached or the artist quit: a loss then just ends the run
    EyeShots shots;
};

class XrFrames final : public interchange::FrameSource, public interchange::Presenter {
public:
    XrFrames(const SessionOptions& o, gl::WindowGl& window, xr::XrSessionRunner& xr,
             interchange::PaintingSession& world, InputLog& log, Autosave& autosave, XrRun& run, bool rebuilt)
        : o_(o),
          window_(window),
          xr_(xr),
          world_(world),
          log_(log),
          autosave_(autosave),
          run_(run),
          rebuilt_(rebuilt) {}

    XrEnd end() const { return end_; }
    const std::string& why_lost() const { return why_lost_; }
    bool ran_a_frame() const { return ran_a_frame_; }

    std::optional<interchange::FrameStart> begin_frame() override {
        const auto t_start = Clock::now();
        while (true) {
            if (stop_requested()) {
                end_ = XrEnd::kStopSignal;
                say("polyvox: " + signal_name(stop_signal()) + " received; stopping after " +
                    std::to_string(run_.frames_done) + " frames");
                return std::nullopt;
            }
            window_.poll_events();
            if (!run_.quit) {
                // The close button: the painting session says whether it may quit now, or asks.
                bool quit = world_.quit_confirmed();
                if (window_.should_close()) {
                    glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
                    quit = world_.ask_to_quit() || quit;
                }
                if (quit) {
                    run_.quit = true;
                    if (!guard([&] { xr_.request_quit(); })) return std::nullopt;
                }
            }
            if (!guard([&] { xr_.poll_events(); })) return std::nullopt;
            if (xr_.rebuild_pending()) {
                lose(xr_.state().state() == XR_SESSION_STATE_LOSS_PENDING
                         ? "the session state is LOSS_PENDING"
                         : "the runtime said the instance will be lost");
                return std::nullopt;
            }
            if (xr_.exit_pending()) return std::nullopt;
            const auto now = Clock::now();
            if (t_quit_ && now - *t_quit_ > std::chrono::seconds(15))
                throw std::runtime_error(
                    "the OpenXR runtime did not end the session within 15 s of the exit request");
            if (!xr_.running()) {
                if (!t_quit_ && !ran_a_frame_ &&
                    now - t_start > (rebuilt_ ? kRebuiltReadyBound : kReadyBound)) {
                    if (!rebuilt_)
                        throw std::runtime_error("the OpenXR session did not become READY within 60 s");
                    lose("the new session did not become READY within 10 s");
                    return std::nullopt;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            interchange::FrameStart f;
            xr::FrameBegin begun;
            if (!guard([&] { begun = xr_.begin_frame(f.input); })) return std::nullopt;
            if (!begun.ran) continue;
            f.render = begun.should_render;
            f.dt_s = std::chrono::duration<float>(now - last_frame_).count();
            last_frame_ = now;
            ran_a_frame_ = true;
            return f;
        }
    }

    int eye_count() const override { return 2; }

    gl::EyeView bind_eye(const interchange::FrameStart& f, int eye) override {
        xr::EyeImage image;
        if (end_ != XrEnd::kLost && guard([&] {
                xr_.set_clip_planes(f.clip.near, f.clip.far);
                image = xr_.acquire_eye(eye);
            })) {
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
        // Lost in this frame: it still finishes, drawn into the mirror window instead.
        int ww = 0, wh = 0;
        window_.framebuffer_size(ww, wh);
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
        return head_view(f.input, std::max(ww, 1), std::max(wh, 1), f.clip);
    }

    void finish_eye(const interchange::FrameStart&, int eye) override {
        if (end_ == XrEnd::kLost) return;
        if (!o_.eye_shots.empty()) {
            run_.shots.rgba[eye] = gl::read_framebuffer_rgba(target_.framebuffer(), width_, height_);
            run_.shots.width = width_;
            run_.shots.height = height_;
        }
        if (eye == 0) {  // the mirror window shows the left eye
            int ww = 0, wh = 0;
            window_.framebuffer_size(ww, wh);
            PV_CHECK_GL(glBlitNamedFramebuffer(target_.framebuffer(), 0, 0, 0, width_, height_, 0, 0, ww, wh,
                                               GL_COLOR_BUFFER_BIT, GL_LINEAR));
        }
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
        guard([&] { xr_.release_eye(eye); });
    }

    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        if (report.stroke_began && end_ != XrEnd::kLost)
            guard([&] { xr_.haptic_pulse(world_.painting_hand(), 0.5f, 0.05f); });
        if (report.tick && end_ != XrEnd::kLost)  // undo or redo from the controller
            guard([&] { xr_.haptic_pulse(world_.painting_hand(), 0.3f, 0.02f); });
        for (const std::string& e : report.errors) say("polyvox: " + e);
        bool submitted = false;
        if (end_ != XrEnd::kLost) guard([&] { submitted = xr_.end_frame(); });
        if (submitted) window_.swap_buffers();
        show_scale();
        if (submitted && !first_submitted_) {
            first_submitted_ = true;
            say(first_frame_line());
        }
        log_.write(f.input, end_ == XrEnd::kLost ? "LOST" : xr::state_name(xr_.state().state()));
        ++run_.frames_done;  // the frame was ticked: the painting holds it, lost or not
        autosave_.after_frame(report, static_cast<uint64_t>(run_.frames_done));
        if (end_ == XrEnd::kLost) return;
        if (o_.frames > 0 && run_.frames_done >= o_.frames && !run_.quit) {
            run_.quit = true;
            t_quit_ = Clock::now();
            say("polyvox: " + std::to_string(run_.frames_done) + " frames done; ending the session");
            guard([&] { xr_.request_quit(); });
        }
    }

private:
    // The trace's scale in the mirror window's title, set when it changes.
    void show_scale() {
        const render::Renderer& r = world_.renderer();
        std::string title = "PolyVox (XR mirror) - " +
                            render::describe_scale(r.resolution_scale(), r.resolution().adapting());
        if (title == title_) return;
        glfwSetWindowTitle(window_.handle(), title.c_str());
        title_ = std::move(title);
    }

    // Runs an OpenXR call; an XrError is the session's loss (returns false, and frames end).
    template <typename F>
    bool guard(F&& call) {
        if (end_ == XrEnd::kLost) return false;
        try {
            call();
            return true;
        } catch (const xr::XrError& e) {
            lose(e.what());
            return false;
        }
    }
    void lose(const std::string& why) {
        end_ = XrEnd::kLost;
        why_lost_ = why;
    }

    const SessionOptions& o_;
    gl::WindowGl& window_;
    xr::XrSessionRunner& xr_;
    interchange::PaintingSession& world_;
    InputLog& log_;
    Autosave& autosave_;
    XrRun& run_;
    bool rebuilt_;
    gl::EyeTarget target_;
    int width_ = 0, height_ = 0;
    Clock::time_point last_frame_ = Clock::now();
    std::optional<Clock::time_point> t_quit_;
    XrEnd end_ = XrEnd::kDone;
    bool first_submitted_ = false;  // "first frame after" is said once
    bool ran_a_frame_ = false;
    std::string why_lost_;
    std::string title_;
};

// After a stop signal: asks the runtime to end the session and runs empty frames (no tick, no
// layer) until it has, for at most kSignalEndBound; then leaves without it.
void end_session_promptly(xr::XrSessionRunner& xr) {
    try {
        xr.request_quit();
        const auto until = Clock::now() + kSignalEndBound;
        while (Clock::now() < until) {
            xr.poll_events();
            if (xr.exit_pending() || xr.rebuild_pending()) return;
            if (!xr.running()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            input::InputFrame ignored;
            if (xr.begin_frame(ignored).ran) xr.end_frame();
        }
        say("polyvox: the OpenXR runtime did not end the session within 2 s; leaving without it");
    } catch (const xr::XrError& e) {
        say(std::string("polyvox: ending the OpenXR session: ") + e.what());
    }
}

// Waits `seconds`, keeping the mirror window alive; false when a stop signal came meanwhile.
bool wait_unless_stopped(gl::WindowGl& window, std::chrono::milliseconds wait) {
    const auto until = Clock::now() + wait;
    while (Clock::now() < until) {
        if (stop_requested()) return false;
        window.poll_events();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return !stop_requested();
}

}  // namespace

int run_xr(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world,
           Autosave& autosave) {
    glfwSwapInterval(0);  // the runtime paces frames; the mirror must not add a vsync wait
    // Adaptive resolution against the headset's 90 Hz, unless pinned.
    world.renderer().set_resolution_policy(
        render::parse_resolution_scale(o.render_scale, render::frame_budget_ms(90)));
    const xr::GlxContext glx = xr::glx_context_from_glfw(window.handle(), 4, 5);
    InputLog log(o.input_log);
    XrRun run;
    xr::XrSessionDesc desc;
    desc.max_eye_width = o.eye_width;
    desc.log = [](const std::string& line) { say("[xr] " + line); };

    // The first session: its errors reach run_session (which may fall back to the desktop).
    auto xr = std::make_unique<xr::XrSessionRunner>(glx, desc);
    say("polyvox: OpenXR session on " + xr->summary());
    bool rebuilt = false;
    int failed_tries = 0;  // since the last session that ran a frame
    int rc = 0;
    while (true) {
        XrEnd end = XrEnd::kDone;
        std::string why;
        bool ran = false;
        {
            XrFrames frames(o, window, *xr, world, log, autosave, run, rebuilt);
            interchange::run_frames(frames, frames, world);
            end = frames.end();
            why = frames.why_lost();
            ran = frames.ran_a_frame();
        }
        if (end == XrEnd::kStopSignal) end_session_promptly(*xr);
        say("polyvox: session states " + xr->state().history());
        xr.reset();
        if (end == XrEnd::kStopSignal) {
            autosave.save_now();
            break;
        }
        if (end != XrEnd::kLost) break;

        // The session is lost: save first, then try to build a new one.
        say("polyvox: the OpenXR session was lost after " + std::to_string(run.frames_done) + " frames (" +
            why + ")");
        autosave.save_now();
        if (run.quit) {
            say("polyvox: a quit was already under way; not building a new session");
            break;
        }
        if (ran) failed_tries = 0;
        say("polyvox: the painting is kept; building a new OpenXR session once a second, at most " +
            std::to_string(kRebuildTries) + " tries");
        while (!xr && failed_tries < kRebuildTries) {
            if (!wait_unless_stopped(window, std::chrono::seconds(1))) break;
            ++failed_tries;
            try {
                xr = std::make_unique<xr::XrSessionRunner>(glx, desc);
                say("polyvox: new OpenXR session on " + xr->summary() + " (try " +
                    std::to_string(failed_tries) + " of " + std::to_string(kRebuildTries) + ")");
            } catch (const std::exception& e) {
                say("polyvox: try " + std::to_string(failed_tries) + " of " + std::to_string(kRebuildTries) +
                    " to build a new OpenXR session failed: " + e.what());
            }
        }
        if (xr) {
            rebuilt = true;
            continue;
        }
        if (stop_requested()) {
            say("polyvox: " + signal_name(stop_signal()) +
                " received while building a new session; stopping");
            if (world.dirty()) autosave.save_now();
        } else {
            say("polyvox: no new OpenXR session after " + std::to_string(kRebuildTries) +
                " tries; ending (the recovery file holds the painting)");
            rc = kExitRuntimeLost;
        }
        break;
    }
    const bool clean = rc == 0 && !stop_requested();
    run.shots.write(o.eye_shots, clean);
    if (clean) say("polyvox: clean exit after " + std::to_string(run.frames_done) + " frames");
    return rc;
}

}  // namespace pv::app
