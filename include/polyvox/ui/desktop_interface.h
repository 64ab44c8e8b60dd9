// desktop_interface.h — the desktop window's screen-space interface (Dear ImGui, not the world
// panel): a menu bar (File, Edit, View), the Tools bar with the brush, the Colour and Layers
// panel, a Memory window, the status bar, messages, the questions the session asks, the help
// overlay and the sketchbook's Open and Save As dialogs (docs/desktop.md).
//
// Like the world menu it changes nothing itself: what the artist does comes back as ui::Actions
// (carried out by the PaintingSession) and as requests only the window can serve (frame the
// camera, quit, pick a colour from the painting).
//
// Use on the thread whose GL context is current, with the window's own GLFW callbacks installed
// first: ImGui's GLFW backend chains to them, so the window still sees every event.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/ui/action.h"
#include "polyvox/ui/menu.h"
#include "polyvox/ui/sketchbook.h"

struct GLFWwindow;
struct ImGuiContext;

namespace pv::ui {

// What the status bar and panels show that the menu context does not hold.
struct DesktopStatus {
    float fps = 0.0f;
    float render_scale = 1.0f;
    bool adapting = false;
    std::string painting;  // the painting's name
    bool unsaved = false;
    glm::vec3 new_layer_centre{0.0f};  // where New layer puts its centre (the canvas's)
    float selected_voxel_size = 0.005f;
    bool picking_colour = false;  // the dropper waits for a click on the painting
    std::filesystem::path documents;
    std::vector<std::string> mesh_extensions;  // what Import reads: ".obj", ...
};

struct DesktopRequests {
    std::vector<Action> actions;
    bool frame = false;        // frame the painting
    bool quit = false;         // the artist asked to quit (the session may ask first)
    bool pick_colour = false;  // arm the dropper: the next left click on the painting picks
};

// The centre of a tool's button, in window pixels (top-left origin): where a click selects it.
struct ToolButton {
    std::string tool;
    glm::vec2 centre{0.0f};
};

class DesktopInterface {
public:
    // Exact colours of the status bar and of error boxes (docs/desktop.md; the desktop tests
    // look for them in screenshots).
    static constexpr unsigned char kStatusBarRgb[3] = {38, 38, 46};
    static constexpr unsigned char kErrorRgb[3] = {140, 20, 20};
    static constexpr float kToolsWidth = 200.0f;
    static constexpr float kSidePanelWidth = 290.0f;

    explicit DesktopInterface(GLFWwindow* window);
    ~DesktopInterface();
    DesktopInterface(const DesktopInterface&) = delete;
    DesktopInterface& operator=(const DesktopInterface&) = delete;

    // Starts ImGui's frame (reads the mouse and keys ImGui's callbacks saw).
    void new_frame();
    // Lays out every window for this frame and returns what the artist did with them. `menu`
    // holds the context (tools, layers, brush, memory), the session's question and toasts.
    DesktopRequests build(Menu& menu, const DesktopStatus& status);
    // Draws what build() laid out into the bound framebuffer (the whole window); or, on a frame
    // that draws nothing, ends ImGui's frame without drawing.
    void render();
    void skip_render();

    // Whether ImGui owns the mouse (the cursor is over a window) or the keyboard (a text field).
    bool wants_mouse() const;
    bool wants_keyboard() const;

    void toggle_help() { help_ = !help_; }
    bool help_open() const { return help_; }
    enum class Dialog { kNone, kOpen, kSaveAs, kImport };
    void open_dialog(Dialog dialog, const std::string& name = "");
    // Esc: closes the help or a dialog; false when there was none (then Esc means quit).
    bool close_top();
    // Whether anything animates (messages fading): the window then keeps drawing.
    bool animating(const Menu& menu) const;

    const std::vector<ToolButton>& tool_buttons() const { return tool_buttons_; }
    // The status bar's text, as drawn (for logs and tests).
    const std::string& status_text() const { return status_text_; }

private:
    void menu_bar(Menu& menu, const DesktopStatus& status, DesktopRequests& out);
    void tools_panel(Menu& menu, const DesktopStatus& status, DesktopRequests& out);
    void side_panel(Menu& menu, const DesktopStatus& status, DesktopRequests& out);
    void memory_window(const Menu& menu);
    void status_bar(const Menu& menu, const DesktopStatus& status);
    void messages(const Menu& menu);
    void question(Menu& menu, DesktopRequests& out);
    void help_overlay();
    void dialog(const DesktopStatus& status, DesktopRequests& out);
    void import_dialog(const DesktopStatus& status, DesktopRequests& out);
    unsigned thumbnail(const std::filesystem::path& png);

    GLFWwindow* window_;
    ImGuiContext* imgui_ = nullptr;
    bool help_ = false;
    bool memory_open_ = false;
    Dialog dialog_ = Dialog::kNone;
    char name_field_[512] = {};
    char layer_name_[128] = {};
    std::optional<LayerId> layer_name_of_;
    std::vector<SketchbookEntry> entries_;
    std::vector<std::filesystem::path> meshes_;  // the Import dialog's list
    struct Thumbnail {
        unsigned texture = 0;
        long long stamp = 0;
    };
    std::map<std::filesystem::path, Thumbnail> thumbnails_;
    std::vector<ToolButton> tool_buttons_;
    std::string status_text_;
};

}  // namespace pv::ui
