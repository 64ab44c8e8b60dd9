// xr_command.cpp — the interactive session (OpenXR or desktop simulator) and `polyvox replay`.
// Sections: 1. shared pieces (input log, views, brushes); 2. XR; 3. desktop; 4. mode choice;
// 5. replay.
#include "xr_command.h"

#include <glad/gl.h>
#include <GLFW/glfw3.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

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

// Where a stroke from this hand would paint: a little ahead of the aim pose.
std::vector<render::BrushPreview> brushes_for(const xr::InputFrame& f) {
    std::vector<render::BrushPreview> out;
    for (int h = 0; h < xr::kHandCount; ++h) {
        const xr::HandInput& hand = f.hands[h];
        if (!hand.aim_valid) continue;
        render::BrushPreview b;
        b.position = hand.aim.position + hand.aim.orientation * glm::vec3(0.0f, 0.0f, -0.06f);
        b.orientation = hand.aim.orientation;
        b.extent = glm::vec3(0.03f);
        b.colour = h == 0 ? glm::vec4(0.3f, 0.6f, 1.0f, 1.0f) : glm::vec4(1.0f, 0.5f, 0.2f, 1.0f);
        out.push_back(b);
    }
    return out;
}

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

struct World {
    std::unique_ptr<cl::Runtime> runtime;
    std::unique_ptr<VoxelState> state;
    std::unique_ptr<ToolExecuter> executer;
    render::Scene scene;
    std::unique_ptr<render::Renderer> renderer;
    render::FrameDesc frame;

    // Needs the GL context current. The painting lives here, outside any XR session, so rebuilding
    // a lost session keeps it.
    World(const std::string& scene_spec, const std::string& cl_device) {
        runtime = std::make_unique<cl::Runtime>(cl::Runtime::create(cl_device));
        state = std::make_unique<VoxelState>(*runtime);
        executer = std::make_unique<ToolExecuter>(*state);
        scene = render::load_scene(scene_spec, *state, *executer);
        renderer = std::make_unique<render::Renderer>(*state);
        frame.svos = scene.svos;
    }
};

void say(const std::string& line) { std::cout << line << std::endl; }

// ---- 2. XR ---------------------------------------------------------------------------------------

int run_xr(const SessionOptions& o, render::WindowGl& window, World& world) {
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
                throw std::runtime_error("the OpenXR runtime did not end the session within 15 s of the exit request");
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
                if (eye.eye == 0) world.renderer->upload();
                world.renderer->draw(view, world.frame);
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
                if (eye.eye == 1) world.renderer->end_frame();
            });
            if (!info.ran) continue;
            if (info.rendered) window.swap_buffers();
            update_mappings(mappings, input);
            for (int h = 0; h < xr::kHandCount; ++h)
                if (mappings[h].event == xr::StrokeEvent::kBegin) xr->haptic_pulse(static_cast<xr::Hand>(h), 0.5f, 0.05f);
            world.frame.brushes = brushes_for(input);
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

int run_desktop(const SessionOptions& o, render::WindowGl& window, World& world) {
    InputLog log(o.input_log);
    xr::DesktopSimulator sim;
    std::array<xr::HandMapping, 2> mappings{};
    auto last = Clock::now();
    int frames_done = 0;
    std::vector<uint8_t> shot;
    int shot_w = 0, shot_h = 0;
    say("polyvox: desktop simulator: WASD/QE move, right-drag look, left button trigger, arrows/Space trackpad, "
        "G grip, M menu, Esc quits");
    while (!window.should_close() && (o.frames == 0 || frames_done < o.frames)) {
        window.poll_events();
        if (glfwGetKey(window.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        const xr::InputFrame input = sim.update(xr::read_glfw_controls(window.handle()), dt);
        update_mappings(mappings, input);
        world.frame.brushes = brushes_for(input);
        int w = 0, h = 0;
        window.framebuffer_size(w, h);
        if (w > 0 && h > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            world.renderer->upload();
            world.renderer->draw(head_view(input, world.scene.eye, world.scene.target, w, h), world.frame);
            world.renderer->end_frame();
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
    app.add_option("--frames", o.frames, "Run this many frames, then end the session cleanly")->check(CLI::NonNegativeNumber);
    app.add_option("--input-log", o.input_log, "Write each frame's input (JSON, one line a frame) to this file");
    auto* desktop = app.add_flag_callback("--desktop", [&o] { o.mode = SessionMode::kDesktop; },
                                          "Use the desktop simulator (mouse and keyboard) even when OpenXR is available");
    app.add_flag_callback("--xr", [&o] { o.mode = SessionMode::kXr; },
                          "Use OpenXR and fail when no runtime is active (default: fall back to the desktop)")
        ->excludes(desktop);
    app.add_option("--eye-shots", o.eye_shots, "Write the last frame's eye images to PREFIX-left.png and PREFIX-right.png");
    app.add_option("--scene", o.scene, "Scene to show: builtin:NAME or a stroke script")->capture_default_str();
    app.add_option("--eye-width", o.eye_width, "XR: cap each eye's swapchain width in pixels")->check(CLI::NonNegativeNumber);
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
        throw std::runtime_error("the desktop simulator needs a display (DISPLAY or WAYLAND_DISPLAY); OpenXR not used: " +
                                 why_not_xr);
    }
    if (!use_xr) say("polyvox: OpenXR not used (" + why_not_xr + "); using the desktop simulator");

    render::WindowGl window(use_xr ? 640 : 1280, use_xr ? 360 : 720, use_xr ? "PolyVox (XR mirror)" : "PolyVox (desktop)");
    World world(o.scene, o.cl_device);
    if (!use_xr) return run_desktop(o, window, world);
    try {
        return run_xr(o, window, world);
    } catch (const xr::XrError& e) {
        if (o.mode == SessionMode::kAuto && xr::means_no_runtime(e.result())) {
            say(std::string("polyvox: OpenXR not used (") + e.what() + "); using the desktop simulator");
            return run_desktop(o, window, world);
        }
        throw;
    }
}

// ---- 5. replay -----------------------------------------------------------------------------------

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o) {
    CLI::App* cmd = app.add_subcommand("replay", "Replay scripted input (an input timeline, JSON) headless");
    cmd->add_option("timeline", o.timeline, "Input timeline file (docs/xr.md)")->required();
    cmd->add_option("--frames", o.frames, "Frames to run (default: the timeline's length)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--fps", o.fps, "Frames per second of timeline time")->capture_default_str()->check(CLI::PositiveNumber);
    cmd->add_option("--input-log", o.input_log, "Write each frame's input (JSON lines) to this file");
    cmd->add_option("--out", o.out, "PNG of the last frame, seen from the scripted head")->capture_default_str();
    cmd->add_option("--scene", o.scene, "builtin:NAME or a stroke script")->capture_default_str();
    cmd->add_option("--size", o.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--cl-device", o.cl_device, "OpenCL device (as for --info)");
    return cmd;
}

int run_replay_command(const ReplayOptions& o) {
    const xr::InputTimeline timeline = xr::InputTimeline::load(o.timeline);
    int w = 640, h = 480;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw std::invalid_argument("--size must be WxH, not \"" + o.size + "\"");
    render::HeadlessGl gl;
    World world(o.scene, o.cl_device);
    render::OffscreenTarget target(w, h);
    InputLog log(o.input_log);
    std::array<xr::HandMapping, 2> mappings{};
    const int frames = o.frames > 0 ? o.frames : int(timeline.duration() * o.fps) + 1;
    for (int i = 0; i < frames; ++i) {
        xr::InputFrame input = timeline.sample(i / o.fps);
        input.frame = static_cast<uint64_t>(i);
        update_mappings(mappings, input);
        world.frame.brushes = brushes_for(input);
        target.bind();
        world.renderer->upload();
        world.renderer->draw(head_view(input, world.scene.eye, world.scene.target, w, h), world.frame);
        world.renderer->end_frame();
        log.write(input, "scripted", mappings);
    }
    render::write_png_rgba8(o.out, w, h, target.read_rgba(), true);
    say("polyvox: replayed " + std::to_string(frames) + " frames of " + o.timeline + "; wrote " + o.out);
    return 0;
}

}  // namespace pv::app
