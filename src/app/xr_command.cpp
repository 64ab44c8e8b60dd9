// xr_command.cpp — the interactive session (OpenXR or desktop simulator) and `polyvox replay`.
// Sections: 1. shared pieces (input log, views, brushes); 2. XR; 3. desktop; 4. mode choice;
// 5. replay.
#include "xr_command.h"

#include "script_replay.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <chrono>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "painting_session.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"
#include "polyvox/render/builtin_scenes.h"
#include "polyvox/render/gl_handle.h"
#include "polyvox/render/headless_gl.h"
#include "polyvox/render/offscreen_target.h"
#include "polyvox/render/png_writer.h"
#include "polyvox/render/renderer.h"
#include "polyvox/render/window_gl.h"
#include "polyvox/xr/desktop_simulator.h"
#include "polyvox/xr/input_mapping.h"
#include "polyvox/xr/input_script.h"
#include "polyvox/xr/runtime_probe.h"
#include "polyvox/xr/xr_check.h"
#include "polyvox/xr/xr_math.h"
#include "polyvox/xr/xr_session.h"

namespace pv::app {
namespace {

using Clock = std::chrono::steady_clock;

// ---- 1. shared pieces ----------------------------------------------------------------------------

class InputLog {
public:
    explicit InputLog(const std::string& path) {
        if (path.empty()) return;
        out_.emplace(path, std::ios::trunc);
        if (!*out_) throw std::runtime_error("cannot write the input log " + path);
    }
    void write(const xr::InputFrame& f, const std::string& state, const std::array<xr::HandMapping, 2>& m) {
        if (!out_) return;
        *out_ << xr::input_log_line(f, state, xr::to_string(m[0].event), xr::to_string(m[1].event)) << '\n';
        out_->flush();  // a killed run still leaves what it saw
    }

private:
    std::optional<std::ofstream> out_;
};

render::View head_view(const xr::InputFrame& f, glm::vec3 fallback_eye, glm::vec3 target, int w, int h) {
    if (!f.head_valid) return render::look_at(fallback_eye, target, 1.0f, w, h);
    render::View v;
    v.view = glm::inverse(xr::to_matrix(f.head));
    v.projection = glm::perspective(1.0f, float(w) / float(h), 0.05f, 1000.0f);
    v.width = w;
    v.height = h;
    return v;
}

void update_mappings(std::array<xr::HandMapping, 2>& mappings, const xr::InputFrame& f) {
    for (int h = 0; h < xr::kHandCount; ++h) mappings[h].update(f.hands[h], f.focused);
}

std::vector<uint8_t> read_framebuffer(GLuint fbo, int w, int h) {
    std::vector<uint8_t> rgba(size_t(w) * size_t(h) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
}

// The painting session, made with the GL context current. It lives outside any XR session, so
// rebuilding a lost session keeps the painting. `scene`: a stroke script, a .pvox, or empty.
std::unique_ptr<PaintingSession> make_session(const std::string& scene, const std::string& cl_device, bool recover) {
    if (scene.rfind("builtin:", 0) == 0)
        throw std::invalid_argument("--scene " + scene +
                                    ": built-in scenes are for `polyvox render`; a session starts from a stroke script "
                                    "(e.g. assets/strokes/sphere.json), a .pvox file, or an empty canvas");
    PaintingSessionDesc desc;
    desc.cl_device = cl_device;
    desc.script = scene;
    desc.recover = recover;
    return std::make_unique<PaintingSession>(desc);
}

void write_voxels(PaintingSession& session, const std::string& path) {
    if (path.empty()) return;
    std::ofstream out(path);
    interchange::write_voxels_csv(session.engine(), out);
    if (!out) throw std::runtime_error("--voxels: cannot write " + path);
    std::cout << "polyvox: wrote " << path << std::endl;
    // Where each layer is now, so a reader can put the voxels in the world (world = position +
    // orientation * voxel_size * (i + 0.5, ...)).
    for (const interchange::Layer& l : session.engine().layers()) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "polyvox: layer %u position %.6f %.6f %.6f orientation %.6f %.6f %.6f %.6f voxel_size %.6f", l.id,
                      l.position.x, l.position.y, l.position.z, l.orientation.w, l.orientation.x, l.orientation.y,
                      l.orientation.z, l.voxel_size);
        std::cout << line << std::endl;
    }
}

void say(const std::string& line) { std::cout << line << std::endl; }

// Where the desktop and replay views look from when the input has no head pose.
const glm::vec3 kFallbackEye{0.0f, 1.6f, 0.6f};
const glm::vec3 kFallbackTarget{0.0f, 1.0f, -0.6f};

// ---- 2. XR ---------------------------------------------------------------------------------------

int run_xr(const SessionOptions& o, render::WindowGl& window, PaintingSession& world) {
    glfwSwapInterval(0);  // the runtime paces frames; the mirror must not add a vsync wait
    const xr::GlxContext glx = xr::glx_context_from_glfw(window.handle(), 4, 5);
    InputLog log(o.input_log);
    std::array<xr::HandMapping, 2> mappings{};
    render::GlFramebuffer fbo;
    {
        GLuint name = 0;
        glCreateFramebuffers(1, &name);
        fbo = render::GlFramebuffer(name);
    }
    std::array<render::GlTexture, 2> own_depth;
    std::array<int, 2> own_depth_w{}, own_depth_h{};
    std::array<std::vector<uint8_t>, 2> shots;
    int shot_w = 0, shot_h = 0;
    int frames_done = 0;
    bool quit = false;
    int builds = 0;
    auto last_frame = Clock::now();

    while (true) {
        xr::XrSessionDesc desc;
        desc.max_eye_width = o.eye_width;
        desc.log = [](const std::string& line) { say("[xr] " + line); };
        std::unique_ptr<xr::XrSessionRunner> xr;
        ++builds;
        xr = std::make_unique<xr::XrSessionRunner>(glx, desc);
        say("polyvox: OpenXR session on " + xr->summary());
        if (quit) xr->request_quit();
        const auto t_start = Clock::now();
        std::optional<Clock::time_point> t_quit;

        while (!xr->exit_pending() && !xr->rebuild_pending()) {
            window.poll_events();
            if (window.should_close() && !quit) {
                quit = true;
                xr->request_quit();
            }
            xr->poll_events();
            if (xr->exit_pending() || xr->rebuild_pending()) break;
            const auto now = Clock::now();
            if (t_quit && now - *t_quit > std::chrono::seconds(15))
                throw std::runtime_error(
                    "the OpenXR runtime did not end the session within 15 s of the exit request");
            if (!xr->running()) {
                if (!t_quit && frames_done == 0 && now - t_start > std::chrono::seconds(60))
                    throw std::runtime_error("the OpenXR session did not become READY within 60 s");
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            xr::InputFrame input;
            const xr::FrameInfo info = xr->frame(input, [&](const xr::EyeImage& eye) {
                GLuint depth = eye.depth_texture;
                if (depth == 0) {
                    auto& tex = own_depth[eye.eye];
                    if (!tex || own_depth_w[eye.eye] != eye.width || own_depth_h[eye.eye] != eye.height) {
                        GLuint name = 0;
                        glCreateTextures(GL_TEXTURE_2D, 1, &name);
                        glTextureStorage2D(name, 1, GL_DEPTH_COMPONENT32F, eye.width, eye.height);
                        tex = render::GlTexture(name);
                        own_depth_w[eye.eye] = eye.width;
                        own_depth_h[eye.eye] = eye.height;
                    }
                    depth = tex.get();
                }
                glNamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, eye.colour_texture, 0);
                glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth, 0);
                if (glCheckNamedFramebufferStatus(fbo.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                    throw std::runtime_error("the swapchain image does not make a complete framebuffer");
                glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
                render::View view;
                view.view = eye.view;
                view.projection = eye.projection;
                view.width = eye.width;
                view.height = eye.height;
                if (eye.eye == 0) {
                    // This frame's input is in: paint first, so a segment shows in its own frame.
                    const auto now_frame = Clock::now();
                    const float dt = std::chrono::duration<float>(now_frame - last_frame).count();
                    last_frame = now_frame;
                    const interchange::FrameReport report = world.frame(input, dt);
                    if (report.stroke_began) xr->haptic_pulse(world.painting_hand(), 0.5f, 0.05f);
                    for (const std::string& e : report.errors) say("polyvox: " + e);
                    world.upload();
                }
                world.draw_eye(view);
                if (!o.eye_shots.empty()) {
                    shots[eye.eye] = read_framebuffer(fbo.get(), eye.width, eye.height);
                    shot_w = eye.width;
                    shot_h = eye.height;
                }
                if (eye.eye == 0) {
                    // The mirror window shows the left eye.
                    int ww = 0, wh = 0;
                    window.framebuffer_size(ww, wh);
                    glBlitNamedFramebuffer(fbo.get(), 0, 0, 0, eye.width, eye.height, 0, 0, ww, wh,
                                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
                }
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                if (eye.eye == 1) world.end_frame();
            });
            if (!info.ran) continue;
            if (info.rendered) window.swap_buffers();
            update_mappings(mappings, input);
            log.write(input, xr::state_name(xr->state().state()), mappings);
            ++frames_done;
            if (o.frames > 0 && frames_done >= o.frames && !quit) {
                quit = true;
                t_quit = Clock::now();
                say("polyvox: " + std::to_string(frames_done) + " frames done; ending the session");
                xr->request_quit();
            }
        }
        const bool rebuild = xr->rebuild_pending() && !quit;
        say("polyvox: session states " + xr->state().history());
        xr.reset();
        if (!rebuild) break;
        if (builds >= 5) throw std::runtime_error("the OpenXR session was lost 5 times; giving up");
        say("polyvox: the OpenXR session was lost; the painting is kept, building a new session in 1 s");
        std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (!o.eye_shots.empty()) {
        if (shots[0].empty()) throw std::runtime_error("--eye-shots: no frame was rendered");
        for (int e = 0; e < 2; ++e) {
            const std::string path = o.eye_shots + (e == 0 ? "-left.png" : "-right.png");
            render::write_png_rgba8(path, shot_w, shot_h, shots[e], true);
            say("polyvox: wrote " + path);
        }
    }
    say("polyvox: clean exit after " + std::to_string(frames_done) + " frames");
    return 0;
}

// ---- 3. desktop ----------------------------------------------------------------------------------

int run_desktop(const SessionOptions& o, render::WindowGl& window, PaintingSession& world) {
    InputLog log(o.input_log);
    xr::DesktopSimulator sim;
    std::array<xr::HandMapping, 2> mappings{};
    auto last = Clock::now();
    int frames_done = 0;
    std::vector<uint8_t> shot;
    int shot_w = 0, shot_h = 0;
    say("polyvox: desktop simulator: WASD/QE move, right-drag look, left button trigger, arrows/Space "
        "trackpad, "
        "G grip, M menu, Esc quits");
    while (!window.should_close() && (o.frames == 0 || frames_done < o.frames)) {
        window.poll_events();
        if (glfwGetKey(window.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        const xr::InputFrame input = sim.update(xr::read_glfw_controls(window.handle()), dt);
        update_mappings(mappings, input);
        const interchange::FrameReport report = world.frame(input, float(dt));
        for (const std::string& e : report.errors) say("polyvox: " + e);
        int w = 0, h = 0;
        window.framebuffer_size(w, h);
        if (w > 0 && h > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            world.upload();
            world.draw_eye(head_view(input, kFallbackEye, kFallbackTarget, w, h));
            world.end_frame();
            if (!o.eye_shots.empty()) {
                shot = read_framebuffer(0, w, h);
                shot_w = w;
                shot_h = h;
            }
        }
        window.swap_buffers();
        log.write(input, "desktop", mappings);
        ++frames_done;
    }
    if (!o.eye_shots.empty() && !shot.empty()) {
        render::write_png_rgba8(o.eye_shots + "-desktop.png", shot_w, shot_h, shot, true);
        say("polyvox: wrote " + o.eye_shots + "-desktop.png");
    }
    say("polyvox: desktop session ended after " + std::to_string(frames_done) + " frames");
    return 0;
}

// ---- 4. mode choice ------------------------------------------------------------------------------

bool has_display() {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

}  // namespace

void add_session_options(CLI::App& app, SessionOptions& o) {
    app.add_option("--frames", o.frames, "Run this many frames, then end the session cleanly")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--input-log", o.input_log,
                   "Write each frame's input (JSON, one line a frame) to this file");
    auto* desktop = app.add_flag_callback(
        "--desktop", [&o] { o.mode = SessionMode::kDesktop; },
        "Use the desktop simulator (mouse and keyboard) even when OpenXR is available");
    app.add_flag_callback(
           "--xr", [&o] { o.mode = SessionMode::kXr; },
           "Use OpenXR and fail when no runtime is active (default: fall back to the desktop)")
        ->excludes(desktop);
    app.add_option("--eye-shots", o.eye_shots,
                   "Write the last frame's eye images to PREFIX-left.png and PREFIX-right.png");
    app.add_option("--scene", o.scene, "Start from a stroke script (.json) or a scene file (.pvox)");
    app.add_option("--voxels", o.voxels, "On exit, write every filled voxel as CSV (layer,i,j,k,r,g,b,a)");
    app.add_flag("--recover", o.recover, "Start from the autosaved painting (~/PolyVox/recovery.pvox)");
    app.add_option("--eye-width", o.eye_width, "XR: cap each eye's swapchain width in pixels")
        ->check(CLI::NonNegativeNumber);
}

bool session_options_given(const SessionOptions& o) {
    return o.mode != SessionMode::kAuto || o.frames > 0 || !o.input_log.empty() || !o.eye_shots.empty();
}

int run_session(const SessionOptions& o, int (*fallback)()) {
    std::string why_not_xr;
    bool use_xr = false;
    if (o.mode != SessionMode::kDesktop) {
        const xr::RuntimeProbe probe = xr::probe_runtime();
        use_xr = probe.present;
        if (!use_xr) why_not_xr = probe.detail;
        if (!use_xr && o.mode == SessionMode::kXr) throw std::runtime_error("--xr: " + probe.detail);
    } else {
        why_not_xr = "--desktop was given";
    }
    if (!use_xr && !has_display()) {
        if (o.mode == SessionMode::kAuto && fallback != nullptr) {
            say("polyvox: OpenXR not used (" + why_not_xr + ") and no display for the desktop simulator");
            return fallback();
        }
        throw std::runtime_error(
            "the desktop simulator needs a display (DISPLAY or WAYLAND_DISPLAY); OpenXR not used: " +
            why_not_xr);
    }
    if (!use_xr) say("polyvox: OpenXR not used (" + why_not_xr + "); using the desktop simulator");

    render::WindowGl window(use_xr ? 640 : 1280, use_xr ? 360 : 720,
                            use_xr ? "PolyVox (XR mirror)" : "PolyVox (desktop)");
    const std::unique_ptr<PaintingSession> world = make_session(o.scene, o.cl_device, o.recover);
    int rc = 0;
    if (!use_xr) {
        rc = run_desktop(o, window, *world);
    } else {
        try {
            rc = run_xr(o, window, *world);
        } catch (const xr::XrError& e) {
            if (o.mode != SessionMode::kAuto || !xr::means_no_runtime(e.result())) throw;
            say(std::string("polyvox: OpenXR not used (") + e.what() + "); using the desktop simulator");
            rc = run_desktop(o, window, *world);
        }
    }
    write_voxels(*world, o.voxels);
    return rc;
}

// ---- 5. replay -----------------------------------------------------------------------------------

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "replay", "Replay a stroke script (docs/replay.md) or an input timeline (docs/xr.md) headless");
    cmd->add_option("script", o.timeline, "Stroke script or input timeline (JSON)")->required();
    cmd->add_option("--frames", o.frames, "Timeline: frames to run (default: its length)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--fps", o.fps, "Timeline: frames per second of timeline time")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--input-log", o.input_log, "Timeline: write each frame's input (JSON lines) to this file");
    cmd->add_option("--png", o.png, "Write a PNG of the painting (a timeline: seen from the scripted head)");
    cmd->add_option("--camera", o.camera, "EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES] for --png (default: framed)");
    cmd->add_option("--voxels", o.voxels, "Write every filled voxel as CSV (layer,i,j,k,r,g,b,a)");
    cmd->add_option("--out", o.out, "Save the painting as a scene file (.pvox)");
    cmd->add_option("--scene", o.scene, "Timeline: the stroke script or .pvox to start from (default: an empty canvas)");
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
    const xr::InputTimeline timeline = xr::InputTimeline::load(o.timeline);
    int w = 640, h = 480;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw std::invalid_argument("--size must be WxH, not \"" + o.size + "\"");
    render::HeadlessGl gl;
    const std::unique_ptr<PaintingSession> world = make_session(o.scene, o.cl_device, false);
    render::OffscreenTarget target(w, h);
    InputLog log(o.input_log);
    std::array<xr::HandMapping, 2> mappings{};
    const int frames = o.frames > 0 ? o.frames : int(timeline.duration() * o.fps) + 1;
    size_t segments = 0;
    for (int i = 0; i < frames; ++i) {
        xr::InputFrame input = timeline.sample(i / o.fps);
        input.frame = static_cast<uint64_t>(i);
        input.time_ns = static_cast<int64_t>(1e9 * i / o.fps);
        update_mappings(mappings, input);
        const interchange::FrameReport report = world->frame(input, float(1.0 / o.fps));
        segments += report.segments;
        for (const std::string& e : report.errors) say("polyvox: " + e);
        target.bind();
        world->upload();
        world->draw_eye(head_view(input, kFallbackEye, kFallbackTarget, w, h));
        world->end_frame();
        log.write(input, "scripted", mappings);
    }
    if (!o.png.empty()) render::write_png_rgba8(o.png, w, h, target.read_rgba(), true);
    write_voxels(*world, o.voxels);
    if (!o.out.empty()) interchange::save_engine_scene(world->engine(), o.out);
    say("polyvox: replayed " + std::to_string(frames) + " frames of " + o.timeline + " (" + std::to_string(segments) +
        " segments painted)" + (o.png.empty() ? "" : "; wrote " + o.png));
    return 0;
}

}  // namespace pv::app
