// desktop_mode.cpp — `polyvox --desktop`: painting with the mouse in a desktop window
// (docs/desktop.md). The window is a frame source and a presenter like the headset:
//
//   begin_frame  GLFW's events (every one, from callbacks; the window waits for them when nothing
//                changes), the screen-space interface (its actions go to the session at once),
//                shortcuts, the camera, and the brush: this frame's InputFrame has the camera as the
//                head and the painting hand where the cursor's tip is, its trigger the left button
//   eyes         one: the painting from the orbit camera; then the depth it left is read back
//                (the layers alone write depth), for the next frame's tip
//   end_frame    the interface drawn over it, the swap
//
// The tip: on the surface under the cursor (input/cursor_brush.h has the rule), or on the painting
// plane through the selected layer's centre facing the camera. A stroke that starts on a surface
// follows the surface as it was at the press (the depth is kept from then) and, off it, the plane
// through the last surface point; one that starts on the plane stays on it.
#include "session_modes.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "desktop_events.h"
#include "frame_sources.h"
#include "polyvox/gl/eye_target.h"
#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/gl/window_gl.h"
#include "polyvox/input/cursor_brush.h"
#include "polyvox/input/desktop_shortcuts.h"
#include "polyvox/input/orbit_camera.h"
#include "polyvox/interchange/controls.h"
#include "polyvox/interchange/frame_loop.h"
#include "polyvox/interchange/layer.h"
#include "polyvox/interchange/mesh_import.h"
#include "polyvox/render/resolution_scale.h"
#include "polyvox/ui/desktop_interface.h"
#include "start_clock.h"
#include "stop_signals.h"

namespace pv::app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr float kBrushStep = 1.2f;      // [ and ] and one Ctrl+wheel click scale the brush by this
constexpr float kStrengthStep = 0.05f;  // one Shift+wheel click
constexpr float kMinBrush = 0.002f;     // metres, the interface's slider range
constexpr float kMaxBrush = 0.5f;
constexpr int kFramesAfterEvent = 3;  // frames drawn after the last event before idling
constexpr double kIdleWait_s = 0.25;  // the longest wait for an event while idle

class DesktopPainting final : public interchange::FrameSource, public interchange::Presenter {
public:
    DesktopPainting(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world,
                    Autosave& autosave)
        : o_(o),
          window_(window),
          world_(world),
          autosave_(autosave),
          log_(o.input_log),
          events_(window.handle()),
          ui_(window.handle()) {
        window_.framebuffer_size(width_, height_);
        camera_.set(glm::vec3(0.0f), 1.0f, 0.0f, -0.3f);
        frame_painting();
    }

    std::optional<interchange::FrameStart> begin_frame() override {
        if (stop_requested()) {
            stopped_ = true;
            say("polyvox: " + signal_name(stop_signal()) + " received; stopping after " +
                std::to_string(frames_done_) + " frames");
            return std::nullopt;
        }
        if (o_.frames > 0 && frames_done_ >= o_.frames) return std::nullopt;
        const bool idle = frames_left_ <= 0 && !painting_ && o_.frames == 0 &&
                          !ui_.animating(world_.menu()) && !world_.menu().question();
        if (idle)
            glfwWaitEventsTimeout(kIdleWait_s);  // an idle PolyVox sleeps until the artist does something
        else
            window_.poll_events();
        if (events_.pending()) frames_left_ = kFramesAfterEvent;

        if (window_.should_close()) {
            glfwSetWindowShouldClose(window_.handle(), GLFW_FALSE);
            if (world_.ask_to_quit()) return std::nullopt;
        }
        if (world_.quit_confirmed()) return std::nullopt;

        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        window_.framebuffer_size(width_, height_);
        const bool visible =
            width_ > 0 && height_ > 0 && glfwGetWindowAttrib(window_.handle(), GLFW_ICONIFIED) == 0;

        ui_.new_frame();
        ui::DesktopRequests requests = ui_.build(world_.menu(), status());
        if (!said_tool_buttons_ && !ui_.tool_buttons().empty()) {
            say_tool_buttons();  // once the session's first frame has listed the tools
            said_tool_buttons_ = true;
        }
        std::vector<ui::Action> actions = std::move(requests.actions);
        if (requests.frame) frame_painting();
        if (requests.pick_colour) picking_ = !picking_;
        if (requests.quit && world_.ask_to_quit()) return std::nullopt;
        for (const DesktopEvent& e : events_.take()) handle(e, actions);
        if (quit_now_) return std::nullopt;
        if (!actions.empty()) {
            const interchange::FrameReport r = world_.frame_actions(actions);
            for (const std::string& e : r.errors) world_.menu().toast(ui::Severity::kError, e, 8.0f);
        }

        interchange::FrameStart f;
        f.input = brush_input(now);
        f.dt_s = float(dt);
        f.min_near = input::OrbitCamera::kNear;
        f.render = visible && (frames_left_ > 0 || o_.frames > 0 || painting_ || frames_done_ < 2 ||
                               ui_.animating(world_.menu()) || world_.menu().question().has_value());
        if (f.render) --frames_left_;
        return f;
    }

    int eye_count() const override { return 1; }

    gl::EyeView bind_eye(const interchange::FrameStart& f, int) override {
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
        clip_ = f.clip;
        return eye_view();
    }

    void finish_eye(const interchange::FrameStart&, int) override {
        // The depth the layers left (overlays do not write it); kept as it is during a stroke.
        if (!painting_) read_depth();
        if (!o_.eye_shots.empty()) {
            shot_ = gl::read_framebuffer_rgba(0, width_, height_);
            shot_w_ = width_;
            shot_h_ = height_;
        }
    }

    void end_frame(const interchange::FrameStart& f, const interchange::FrameReport& report) override {
        for (const std::string& e : report.errors) say("polyvox: " + e);
        say_new_messages();
        if (f.render) {
            PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
            PV_CHECK_GL(glViewport(0, 0, width_, height_));
            ui_.render();
            window_.swap_buffers();
            const auto now = Clock::now();
            const double ms = std::chrono::duration<double, std::milli>(now - last_drawn_).count();
            last_drawn_ = now;
            if (frames_done_ > 0 && ms > 0.0)
                fps_ = fps_ <= 0.0f ? float(1000.0 / ms) : 0.9f * fps_ + 0.1f * float(1000.0 / ms);
        } else {
            ui_.skip_render();
        }
        show_title();
        log_.write(f.input, "desktop");
        ++frames_done_;
        if (frames_done_ == 1) {
            say(first_frame_line());
            say_camera();
        }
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
    glm::vec2 viewport() const { return {float(width_), float(height_)}; }
    float aspect() const { return height_ > 0 ? float(width_) / float(height_) : 1.0f; }

    gl::EyeView eye_view() const {
        gl::EyeView v;
        v.view = camera_.view();
        // The camera's far plane, or the scene's when that is farther (a painting a kilometre across).
        v.projection = render::with_clip_planes(camera_.projection(aspect()),
                                                {clip_.near, std::max(camera_.far_plane(), clip_.far)});
        v.width = width_;
        v.height = height_;
        return v;
    }

    // The selected layer (or the first), for the painting plane and New layer.
    const interchange::Layer* canvas() const {
        const interchange::Engine& e = world_.engine();
        if (const auto s = e.selected())
            for (const interchange::Layer& l : e.layers())
                if (l.id == *s) return &l;
        return e.layers().empty() ? nullptr : &e.layers().front();
    }
    glm::vec3 canvas_centre() const {
        const interchange::Layer* l = canvas();
        if (l == nullptr) return camera_.target();
        const float half = 0.5f * float(1u << world_.engine().state().depth(l->svo));
        return interchange::world_from_layer(*l, glm::vec3(half));
    }

    ui::DesktopStatus status() const {
        ui::DesktopStatus s;
        s.fps = fps_;
        s.render_scale = world_.renderer().resolution_scale();
        s.adapting = world_.renderer().resolution().adapting();
        s.painting = world_.painting_name();
        s.unsaved = world_.unsaved();
        s.new_layer_centre = canvas_centre();
        if (const interchange::Layer* l = canvas()) s.selected_voxel_size = l->voxel_size;
        s.picking_colour = picking_;
        s.documents = world_.documents();
        s.mesh_extensions = interchange::mesh_import_extensions();
        return s;
    }

    void frame_painting() {
        const auto [lo, hi] = world_.visible_bounds();
        camera_.frame(lo, hi, aspect());
        plane_offset_ = 0.0f;
        if (frames_done_ > 0) say_camera();
    }

    void say_camera() const {
        const glm::vec3 e = camera_.eye(), t = camera_.target(), u = camera_.up();
        char line[320];
        std::snprintf(line, sizeof line,
                      "polyvox: camera eye %.6f %.6f %.6f target %.6f %.6f %.6f up %.6f %.6f %.6f fov_y %.6f "
                      "viewport %d %d",
                      double(e.x), double(e.y), double(e.z), double(t.x), double(t.y), double(t.z),
                      double(u.x), double(u.y), double(u.z), double(glm::degrees(input::OrbitCamera::kFovY)),
                      width_, height_);
        say(line);
    }

    void say_tool_buttons() const {
        std::string line = "polyvox: tool buttons:";
        const auto& buttons = ui_.tool_buttons();
        for (size_t i = 0; i < buttons.size(); ++i)
            line += (i ? ", " : " ") + buttons[i].tool + " " +
                    std::to_string(int(std::lround(buttons[i].centre.x))) + " " +
                    std::to_string(int(std::lround(buttons[i].centre.y)));
        say(line);
    }

    void show_title() {
        const render::Renderer& r = world_.renderer();
        std::string title = "PolyVox - " + world_.painting_name() + (world_.unsaved() ? " (unsaved)" : "") +
                            " - " + render::describe_scale(r.resolution_scale(), r.resolution().adapting());
        if (title == title_) return;
        glfwSetWindowTitle(window_.handle(), title.c_str());
        title_ = std::move(title);
    }

    // Each message once on stdout as well as on screen, as it appears.
    void say_new_messages() {
        std::vector<std::string> now;
        for (const ui::Toast& t : world_.menu().toasts()) {
            now.push_back(t.text);
            if (std::find(messages_.begin(), messages_.end(), t.text) == messages_.end())
                say(std::string("polyvox: ") +
                    (t.severity == ui::Severity::kError     ? "error: "
                     : t.severity == ui::Severity::kWarning ? "warning: "
                                                            : "") +
                    t.text);
        }
        messages_ = std::move(now);
    }

    void read_depth() {
        if (width_ <= 0 || height_ <= 0) return;
        depth_.x0 = depth_.y0 = 0;
        depth_.width = width_;
        depth_.height = height_;
        depth_.depth.resize(size_t(width_) * size_t(height_));
        PV_CHECK_GL(glPixelStorei(GL_PACK_ALIGNMENT, 4));
        PV_CHECK_GL(glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth_.depth.data()));
        const gl::EyeView v = eye_view();
        depth_clip_ = v.projection * v.view;
        depth_viewport_ = viewport();
    }

    // The surface under the cursor in the depth kept for this purpose.
    std::optional<input::SurfacePoint> surface(const input::DepthImage& image, const glm::mat4& clip,
                                               glm::vec2 vp) const {
        return input::surface_at(image, clip, cursor_ + glm::vec2(0.5f), vp);
    }

    // `straight`: Shift was held at the press, a straight line from here to the release.
    void begin_stroke(bool straight) {
        painting_ = true;
        straight_ = straight;
        stroke_depth_ = depth_;
        stroke_clip_ = depth_clip_;
        stroke_viewport_ = depth_viewport_;
        const auto s = surface(stroke_depth_, stroke_clip_, stroke_viewport_);
        stroke_on_surface_ = s.has_value();
        if (s) last_surface_ = s->position;
        stroke_plane_point_ = s ? s->position : canvas_centre() + camera_.forward() * plane_offset_;
    }

    interchange::Brush engine_brush() const { return world_.engine().brush(); }
    float tip_radius() const {
        const glm::vec3 e = engine_brush().extent;
        return 0.5f * std::min(e.x, std::min(e.y, e.z));
    }

    // Where the tip is this frame, or nothing (the cursor is over the interface or outside).
    std::optional<glm::vec3> tip() {
        if (!cursor_in_ || ui_.wants_mouse() || orbiting_ || panning_) return std::nullopt;
        const input::CameraRay ray = camera_.ray(cursor_ + glm::vec2(0.5f), viewport());
        const std::string tool = engine_brush().tool;
        if (painting_) {
            if (!stroke_on_surface_) {
                const auto p = input::ray_plane(ray, stroke_plane_point_, camera_.forward());
                return p ? std::optional<glm::vec3>(*p) : std::nullopt;
            }
            const auto s = surface(stroke_depth_, stroke_clip_, stroke_viewport_);
            if (s) {
                last_surface_ = s->position;
                const auto t = input::place_tip(s, ray, tool, tip_radius(), last_surface_, camera_.forward());
                return t ? std::optional<glm::vec3>(t->position) : std::nullopt;
            }
            const auto p = input::ray_plane(ray, last_surface_, camera_.forward());
            return p ? std::optional<glm::vec3>(*p) : std::nullopt;
        }
        const auto t =
            input::place_tip(surface(depth_, depth_clip_, depth_viewport_), ray, tool, tip_radius(),
                             canvas_centre() + camera_.forward() * plane_offset_, camera_.forward());
        return t ? std::optional<glm::vec3>(t->position) : std::nullopt;
    }

    input::InputFrame brush_input(Clock::time_point now) {
        input::InputFrame f;
        f.frame = uint64_t(frames_done_);
        f.time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now - start_).count();
        f.source = input::InputSource::kDesktop;
        f.focused = true;
        f.head_valid = true;
        f.head = camera_.pose();
        input::HandInput& hand = f.hand(world_.painting_hand());
        hand.active = true;
        if (const auto t = tip()) {
            // The session puts the tip tip_offset ahead of the aim pose, along its -z.
            const float offset = interchange::ControlSettings{}.tip_offset;
            hand.aim.orientation = f.head.orientation;
            hand.aim.position = *t - camera_.forward() * offset;
            hand.grip = hand.aim;
            hand.aim_valid = hand.grip_valid = true;
            hand.trigger = painting_ ? 1.0f : 0.0f;
        }
        // A straight line is the headset's gesture: the other hand's trigger held at the press.
        const input::Hand other =
            world_.painting_hand() == input::Hand::kLeft ? input::Hand::kRight : input::Hand::kLeft;
        f.hand(other).trigger = painting_ && straight_ ? 1.0f : 0.0f;
        return f;
    }

    void set_brush(const std::function<void(ui::Brush&)>& change, std::vector<ui::Action>& actions) {
        ui::Brush b = world_.menu().context().brush;
        for (const ui::Action& a : actions)
            if (const auto* s = std::get_if<ui::action::SetBrush>(&a)) b = s->brush;
        change(b);
        actions.push_back(ui::action::SetBrush{b});
    }

    void scale_brush(float factor, std::vector<ui::Action>& actions) {
        set_brush(
            [&](ui::Brush& b) {
                const float largest = std::max(b.extent.x, std::max(b.extent.y, b.extent.z));
                const float smallest = std::min(b.extent.x, std::min(b.extent.y, b.extent.z));
                const float k = std::clamp(factor, kMinBrush / smallest, kMaxBrush / largest);
                b.extent *= k;
            },
            actions);
    }

    void pick_colour() {
        picking_ = false;
        const auto s = surface(depth_, depth_clip_, depth_viewport_);
        if (!s) return world_.menu().toast(ui::Severity::kInfo, "no painting under the cursor to pick from");
        // Just inside the surface: the depth lands on the boundary of the last filled voxel.
        const interchange::Layer* l = canvas();
        const float inside = 0.25f * (l ? l->voxel_size : 0.005f);
        const auto picked = world_.engine().colour_at(s->position - s->normal * inside);
        if (!picked) return world_.menu().toast(ui::Severity::kInfo, "no painted voxel under the cursor");
        std::vector<ui::Action> actions;
        set_brush([&](ui::Brush& b) { b.colour = glm::vec4(glm::vec3(picked->colour), 1.0f); }, actions);
        world_.menu().remember_colour(glm::vec4(glm::vec3(picked->colour), 1.0f));
        world_.frame_actions(actions);
    }

    void command(const input::Shortcut& s, std::vector<ui::Action>& actions) {
        using C = input::DesktopCommand;
        switch (s.command) {
            case C::kUndo:
                actions.push_back(ui::action::Undo{});
                break;
            case C::kRedo:
                actions.push_back(ui::action::Redo{});
                break;
            case C::kSave:
                actions.push_back(ui::action::Save{});
                break;
            case C::kSaveAs:
                ui_.open_dialog(ui::DesktopInterface::Dialog::kSaveAs, world_.painting_name());
                break;
            case C::kOpen:
                ui_.open_dialog(ui::DesktopInterface::Dialog::kOpen);
                break;
            case C::kNew:
                actions.push_back(ui::action::NewPainting{});
                break;
            case C::kHelp:
                ui_.toggle_help();
                break;
            case C::kFrame:
                frame_painting();
                break;
            case C::kBrushSmaller:
                scale_brush(1.0f / kBrushStep, actions);
                break;
            case C::kBrushLarger:
                scale_brush(kBrushStep, actions);
                break;
            case C::kPickColour:
                picking_ = !picking_;
                break;
            case C::kTool: {
                const auto& tools = world_.menu().context().tools;
                if (s.tool >= 1 && size_t(s.tool) <= tools.size())
                    actions.push_back(ui::action::SetTool{tools[size_t(s.tool) - 1]});
                break;
            }
            case C::kQuit:
                if (world_.menu().question()) {  // Esc dismisses a question, as Back does in the headset
                    const std::vector<ui::Action> a = world_.menu().answer_question(-1);
                    actions.insert(actions.end(), a.begin(), a.end());
                    break;
                }
                if (ui_.close_top()) break;
                if (picking_) {
                    picking_ = false;
                    break;
                }
                if (world_.ask_to_quit()) quit_now_ = true;
                break;
        }
    }

    void handle(const DesktopEvent& e, std::vector<ui::Action>& actions) {
        switch (e.kind) {
            case DesktopEvent::Kind::kKey: {
                if (!e.down || ui_.wants_keyboard()) return;
                const auto s = input::find_shortcut(e.code, e.mods);
                if (!s) return;
                // Held keys repeat only what makes sense to repeat.
                const bool repeats = s->command == input::DesktopCommand::kBrushSmaller ||
                                     s->command == input::DesktopCommand::kBrushLarger ||
                                     s->command == input::DesktopCommand::kUndo ||
                                     s->command == input::DesktopCommand::kRedo;
                if (e.repeat && !repeats) return;
                if (painting_ && s->command != input::DesktopCommand::kBrushSmaller &&
                    s->command != input::DesktopCommand::kBrushLarger)
                    return;  // undo or open in the middle of a stroke would cut it
                command(*s, actions);
                return;
            }
            case DesktopEvent::Kind::kCursor: {
                const glm::vec2 p(e.value);
                const glm::vec2 d = p - cursor_;
                cursor_ = p;
                cursor_in_ = p.x >= 0.0f && p.y >= 0.0f && p.x < float(width_) && p.y < float(height_);
                if (orbiting_) camera_.orbit(d.x, d.y);
                if (panning_) camera_.pan(d.x, d.y, float(height_));
                return;
            }
            case DesktopEvent::Kind::kButton: {
                cursor_ = glm::vec2(e.value);
                if (!e.down) {
                    if (e.code == GLFW_MOUSE_BUTTON_LEFT) painting_ = false;
                    if (e.code == GLFW_MOUSE_BUTTON_LEFT || e.code == GLFW_MOUSE_BUTTON_MIDDLE)
                        orbiting_ = panning_ = false;
                    return;
                }
                if (ui_.wants_mouse() || painting_ || orbiting_ || panning_) return;
                const bool alt = (e.mods & GLFW_MOD_ALT) != 0, shift = (e.mods & GLFW_MOD_SHIFT) != 0;
                if (e.code == GLFW_MOUSE_BUTTON_MIDDLE) {
                    (shift ? panning_ : orbiting_) = true;
                } else if (e.code == GLFW_MOUSE_BUTTON_LEFT) {
                    if (alt)
                        orbiting_ = true;
                    else if (picking_)
                        pick_colour();
                    else
                        begin_stroke(shift);
                }
                return;
            }
            case DesktopEvent::Kind::kScroll: {
                const double steps =
                    e.value.y != 0.0 ? e.value.y : e.value.x;  // Shift+wheel may come sideways
                if (steps == 0.0 || ui_.wants_mouse()) return;
                if (e.mods & GLFW_MOD_CONTROL) {
                    scale_brush(float(std::pow(double(kBrushStep), steps)), actions);
                } else if (e.mods & GLFW_MOD_SHIFT) {
                    set_brush(
                        [&](ui::Brush& b) {
                            b.weight = std::clamp(b.weight + kStrengthStep * float(steps), 0.0f, 1.0f);
                        },
                        actions);
                } else if (e.mods & GLFW_MOD_ALT) {
                    plane_offset_ -= float(steps) * 0.05f * camera_.distance();
                } else if (!painting_) {
                    camera_.zoom(float(steps), cursor_ + glm::vec2(0.5f), viewport());
                }
                return;
            }
        }
    }

    const SessionOptions& o_;
    gl::WindowGl& window_;
    interchange::PaintingSession& world_;
    Autosave& autosave_;
    InputLog log_;
    DesktopEvents events_;  // before ui_: ImGui's GLFW backend chains to these callbacks
    ui::DesktopInterface ui_;
    input::OrbitCamera camera_;
    std::string title_;
    Clock::time_point start_ = Clock::now(), last_ = Clock::now(), last_drawn_ = Clock::now();
    int width_ = 0, height_ = 0;
    render::ClipPlanes clip_;  // this frame's (FrameStart::clip)
    int frames_done_ = 0;
    int frames_left_ = kFramesAfterEvent;
    float fps_ = 0.0f;
    bool stopped_ = false;
    bool quit_now_ = false;
    bool said_tool_buttons_ = false;
    std::vector<std::string> messages_;  // the messages on screen at the last frame
    // The mouse.
    glm::vec2 cursor_{0.0f};
    bool cursor_in_ = false;
    bool painting_ = false, orbiting_ = false, panning_ = false, picking_ = false, straight_ = false;
    float plane_offset_ = 0.0f;  // the painting plane, metres beyond the canvas centre along the view
    // The depth of the last frame drawn, and what it was drawn with.
    input::DepthImage depth_;
    glm::mat4 depth_clip_{1.0f};
    glm::vec2 depth_viewport_{0.0f};
    // The stroke's: the depth at its press.
    input::DepthImage stroke_depth_;
    glm::mat4 stroke_clip_{1.0f};
    glm::vec2 stroke_viewport_{0.0f};
    bool stroke_on_surface_ = false;
    glm::vec3 stroke_plane_point_{0.0f}, last_surface_{0.0f};
    std::vector<uint8_t> shot_;
    int shot_w_ = 0, shot_h_ = 0;
};

}  // namespace

int run_desktop(const SessionOptions& o, gl::WindowGl& window, interchange::PaintingSession& world,
                Autosave& autosave) {
    say("polyvox: desktop: left drag paints, middle drag (or Alt+left) orbits, wheel zooms, F1 shows every "
        "control");
    DesktopPainting frames(o, window, world, autosave);
    interchange::run_frames(frames, frames, world);
    if (frames.stopped()) autosave.save_now();
    frames.write_shot();
    say("polyvox: desktop session ended after " + std::to_string(frames.frames_done()) + " frames");
    return 0;
}

}  // namespace pv::app
