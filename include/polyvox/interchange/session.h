// painting_session.h — PolyVox as the artist uses it, whatever the input source: the Interchange
// (Engine + MainLoop), the world-space menu (model, placement, panel) and the Renderer, driven
// one frame at a time by an InputFrame. The XR session, the desktop simulator and the headless
// tests all run this; only where the input comes from and where the eyes are drawn differ.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polyvox/interchange/main_loop.h"
#include "polyvox/interchange/scene_file.h"
#include "polyvox/interchange/tool_watcher.h"
#include "polyvox/render/renderer.h"
#include "polyvox/ui/laser_beam.h"
#include "polyvox/ui/menu.h"
#include "polyvox/ui/menu_panel.h"
#include "polyvox/ui/placement.h"
#include "polyvox/ui/quick_controls.h"
#include "polyvox/yggdrasil/memory_report.h"
#include "polyvox/yggdrasil/tool_program.h"

namespace pv::interchange {

struct PaintingSessionDesc {
    std::string cl_device;
    std::string script;                   // a stroke script (.json) or a scene (.pvox) to start from;
                                          // empty: one empty canvas
    std::filesystem::path documents;      // where Save, Export and autosave write; empty: ~/PolyVox
    bool recover = false;                 // start from the autosaved recovery file
    bool recovery = true;                 // keep a recovery file in `documents` (move an earlier
                                          // one aside, autosave, write on exit); false: none is
                                          // read, moved or written (a replay without --documents)
    double autosave_s = 180.0;            // seconds between autosaves, on the frames' dt (in replay:
                                          // timeline time); 0: never (on exit still)
    std::filesystem::path settings_path;  // empty: ui::default_settings_path()
    bool menu = true;                     // the world-space menu (needs a GL context)
    bool prebuild_tools = false;          // build every tool on a background thread from the start,
                                          // so no tool's first stroke waits for the compiler (the
                                          // window and the headset; tests leave it off)
};

class PaintingSession {
public:
    // Needs the GL context current.
    explicit PaintingSession(const PaintingSessionDesc& desc);
    ~PaintingSession();  // saves the recovery file

    // The files Save, Export and the autosave use. A painting has a name ("painting" until Save
    // As or Open gives it another): Save writes <documents>/<name>.pvox and, beside it, a
    // thumbnail <name>.png for the sketchbook (desktop); Export writes <name>.glb.
    const std::string& painting_name() const { return name_; }
    std::filesystem::path documents() const { return documents_; }
    std::filesystem::path scene_path() const { return documents_ / (name_ + ".pvox"); }
    std::filesystem::path thumbnail_path() const { return documents_ / (name_ + ".png"); }
    std::filesystem::path recovery_path() const { return documents_ / "recovery.pvox"; }
    std::filesystem::path export_path() const { return documents_ / (name_ + ".glb"); }
    // Why `name` cannot name a painting (empty, a path, hidden, too long, a reserved name), or
    // empty when it can.
    static std::string painting_name_problem(const std::string& name);
    // An earlier session's recovery file found at start, moved aside so this session's autosave
    // cannot overwrite it (recovery-YYYYMMDD-HHMMSS.pvox), and offered: restore / keep / discard.
    const std::filesystem::path& earlier_recovery() const { return earlier_recovery_; }
    // Writes the recovery file now (atomically) if the painting changed since the last save or
    // autosave; returns whether it wrote. Throws on a write error.
    bool save_recovery();
    // Whether this session keeps a recovery file at all (PaintingSessionDesc::recovery).
    bool keeps_recovery() const { return recovery_; }
    // Whether the painting has changes that no save or autosave holds.
    bool dirty() const { return dirty_; }
    // Whether it has changes since the last Save (or Open): what quitting would ask about.
    bool unsaved() const { return unsaved_; }
    // Seconds between autosaves while there are changes (0: never; on exit still).
    double autosave_interval() const { return autosave_s_; }

    // The artist asked to quit (Esc, the window's close button, the runtime's exit request).
    // True when it may quit now (nothing unsaved); otherwise the menu asks (save and quit /
    // quit without saving / cancel) and quit_confirmed() turns true once they choose to quit.
    bool ask_to_quit();
    bool quit_confirmed() const { return quit_confirmed_; }

    // One frame: the menu's trackpad navigation and laser, then strokes and grabs, then the
    // commands on the engine (the memory flag loop inside), warnings as toasts.
    FrameReport frame(const input::InputFrame& input, float dt_s);
    // Carries out menu actions outside a frame (what a frame does with the menu's own).
    FrameReport frame_actions(const std::vector<ui::Action>& actions);

    // The world box (min, max) of what is painted in the visible layers (voxel_state/
    // content_bounds.h: coarse); with nothing painted, the visible layers' boxes; with no visible
    // layer, a 1 m box where the canvas would be. What the desktop camera frames.
    std::pair<glm::vec3, glm::vec3> visible_bounds() const;

    // The scene for this frame: visible layers, the brush previews (coloured by tool: `remove`
    // red, `smooth` blue, others the brush's colour), the selected layer's outline.
    render::FrameDesc scene() const;
    // Near and far planes that hold the whole scene seen from `eye` (render::clip_planes_for).
    render::ClipPlanes clip_planes(glm::vec3 eye, float min_near) const;
    // Draws one eye into the bound framebuffer: the painting, then the menu panel in the world.
    void draw_eye(const render::View& view, bool clear = true);
    void end_frame() { renderer_.end_frame(); }
    void upload() { renderer_.upload(); }

    Engine& engine() { return *engine_; }
    cl::Runtime& runtime() { return *runtime_; }
    render::Renderer& renderer() { return renderer_; }
    ui::Menu& menu() { return menu_; }
    // Removes the world panel (the desktop window draws its own interface instead).
    void drop_world_menu() { panel_.reset(), laser_beam_.reset(); }
    const ui::PanelPose& panel_pose() const { return panel_pose_; }
    input::Hand painting_hand() const { return settings_.dominant_hand; }
    // Where the world is in the room (the grips move it; View > Reset view puts it back).
    const Navigation& navigation() const { return loop_.navigation(); }

private:
    std::vector<Command> carry_out(const std::vector<ui::Action>& actions, const input::InputFrame& input);
    void save_to(const std::filesystem::path& path, const char* what);
    ui::MenuContext menu_context();
    void answer(const ui::action::Answer& a);
    bool open_scene_now();
    bool save_scene_now();
    void write_thumbnail();
    // After a painting is opened: the menu's brush and recent colours become the file's.
    void adopt_opened(const SceneData& scene);
    void import_mesh_now(const ui::action::ImportMesh& mesh);
    void new_painting_now();
    void restore_earlier_recovery();
    void autosave(float dt_s, FrameReport& report);
    void watch_memory(bool between_strokes);
    void watch_tools(float dt_s);
    void log_navigation(const input::InputFrame& input);
    // The tool's header (cached; a hot reload forgets it) and the artist's parameter values.
    const ToolInfo& tool_info_cached(const std::string& tool);
    glm::vec4 tool_params(const std::string& tool);

    std::unique_ptr<cl::Runtime> runtime_;
    std::unique_ptr<ToolPrebuilder> prebuilder_;  // before the Engine: tools build while it starts
    SceneData opened_at_start_;                   // a .pvox (or --recover) opened before the menu existed
    std::unique_ptr<Engine> engine_;
    MainLoop loop_;
    render::Renderer renderer_;
    std::filesystem::path settings_path_;
    ui::PanelSettings settings_;
    ui::Brush ui_brush_;
    ui::Menu menu_;
    ui::Placement placement_;
    std::array<ui::PadNavigator, input::kHandCount> pads_;
    ui::QuickControls quick_;
    ToolWatcher tool_watcher_;  // hot reload: kernels/tools as at the last look
    double since_tool_check_s_ = 0.0;
    bool dropper_armed_ = false;            // the next trigger press picks a colour
    bool dropper_press_ = false;            // this press of the trigger is the dropper's (until released)
    bool mirror_armed_ = false;             // the next trigger press places the mirror plane
    bool mirror_press_ = false;             // this press of the trigger placed it (until released)
    std::vector<Command> engine_commands_;  // for this frame's engine, from outside the menu
    Navigation logged_navigation_;          // the last one log_navigation printed
    std::map<std::string, ToolInfo> tool_infos_;
    std::map<std::string, glm::vec4> param_values_;  // per tool, in its params[] slots
    std::unique_ptr<ui::MenuPanel> panel_;
    // The painting hand's laser, drawn in each eye after the panel (this frame's; none: not drawn).
    struct Laser {
        glm::vec3 origin, direction;
        float length;
        bool on_panel;
    };
    static constexpr float kLaserReach_m = 0.6f;
    std::unique_ptr<ui::LaserBeam> laser_beam_;
    std::optional<Laser> laser_;
    ui::PanelPose panel_pose_;
    ui::PointerInput pointer_;
    input::InputFrame last_input_;
    uint64_t frames_ = 0;
    MemoryReport memory_;
    std::vector<std::string> tool_names_;
    std::filesystem::path documents_;
    std::vector<std::string> mesh_files_;  // the File > Import page's list (menu_context)
    bool mesh_files_listed_ = false;
    std::string name_ = "painting";
    std::string pending_open_;  // the painting an Open question is about
    double autosave_s_ = 0.0;
    bool recovery_ = true;
    double since_autosave_s_ = 0.0;
    bool dirty_ = false;    // changed since the last save or autosave
    bool unsaved_ = false;  // changed since the last Save or Open
    bool quit_confirmed_ = false;
    std::optional<uint64_t> failed_recovery_frame_;  // when the last recovery write failed
    std::filesystem::path earlier_recovery_;
    MemoryLevel announced_level_ = MemoryLevel::kOk;
};

}  // namespace pv::interchange
