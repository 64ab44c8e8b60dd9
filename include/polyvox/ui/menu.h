// menu.h — the menu model (design document 4.4): states, the tree of pages and elements, focus and
// navigation, toasts. Plain C++, no GL and no ImGui: menu_panel.h draws it.
//
// States: kInactive shows three elements (open menu, rotation lock, move panel). kActive shows a page
// of the tree; every page starts with Back, and Back on the top page returns to kInactive. The top
// page also has the inactive state's rotation lock and move panel, then the traversal nodes Tools,
// Brush, Layers, Edit, File, Memory, Settings.
//
// Each frame: set_context() with what is true now, then navigate() per trackpad event (PadNavigator
// makes them) and activate()/set_value() for what the laser or mouse did; each returns the Actions to
// carry out. tick() ages the toasts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/input/input_frame.h"
#include "polyvox/ui/action.h"
#include "polyvox/ui/settings.h"

namespace pv::ui {

struct LayerInfo {
    LayerId id;
    std::string name;
    bool visible = true;
    float voxel_size = 0.005f;  // metres per leaf voxel
    int depth = 10;             // PV_MIN_DEPTH..PV_MAX_DEPTH
    int mirror_axis = -1;       // -1 none, 0..2 the plane through the centre across x, y, z; 3 another
    int radial_copies = 1;      // 1: no radial symmetry
};

// Which back ends exist yet. An element whose back end is missing is shown disabled with a note.
struct Backends {
    bool layer_depth = false;  // changing an existing SVO's depth (not only culling's)
};

// Everything the menu shows, as the engine says it is this frame.
// What the Memory page shows: the Memory Manager's report as the session copies it in, so the
// menu does not depend on Yggdrasil.
enum class MemoryLevel { kOk, kLow, kCritical };
struct MemoryStatus {
    uint64_t capacity_bytes = 0;  // the Data Buffer
    uint64_t used_bytes = 0;
    uint32_t heap_sets = 0;
    uint32_t min_set_length = 0;  // free nodes in the shortest and longest heap set
    uint32_t max_set_length = 0;
    MemoryLevel level = MemoryLevel::kOk;
    bool needs_balancing = false;
};

// One parameter the current tool's file declares (`// @param`, docs/tools.md), as a slider.
struct ToolParamInfo {
    std::string name;
    float min = 0.0f, max = 1.0f, value = 0.0f;
    std::string description;
};

// Where the world is in the room (interchange/navigation.h) and what the grips move.
struct ViewInfo {
    float scale = 1.0f;  // the world shown at this size
    bool grab_layer = false;
    bool free_turn = false;
};

struct MenuContext {
    std::vector<std::string> tools;  // list_tools() names, sorted
    std::string tool;                // the current tool
    std::vector<LayerInfo> layers;
    std::optional<LayerId> selected;
    MemoryStatus memory;
    // The undo history: what it holds and its bound (docs/history.md).
    uint64_t history_bytes = 0;
    uint64_t history_max_bytes = 0;
    uint32_t history_entries = 0;
    Brush brush;
    PanelSettings settings;
    Backends backends;
    ViewInfo view;
    std::vector<ToolParamInfo> tool_params;  // the current tool's, with the artist's values
    // The File > Import page: the mesh files in the documents folder (full paths, sorted) and the
    // folder, as the session found them when the page was last shown.
    std::vector<std::string> mesh_files;
    std::string documents;
};

enum class MenuState : uint8_t { kInactive, kActive };

enum class Page : uint8_t {
    kInactive,
    kTop,
    kTools,
    kBrush,
    kColour,
    kLayers,
    kLayer,
    kEdit,
    kFile,
    kMemory,
    kSettings,
    kView,      // navigation: the world's scale, what the grips move, reset view
    kImport,    // File > Import: the mesh files in the documents folder
    kQuestion,  // what Menu::ask asked: the question, then one button per answer
};
const char* to_string(Page page);

// What a row is. Every row takes the focus (so disabled rows and warnings can be read).
enum class ElementKind : uint8_t {
    kBack,    // press: the parent page (the top page: the inactive state)
    kPage,    // press or right: opens `target`
    kButton,  // press: does its thing
    kToggle,  // press: flips `on`
    kChoice,  // press or right: next option; left: previous
    kSlider,  // left/right: one step down/up (times `step`, or plus `step` when !log_steps)
    kSwatch,  // press: sets the brush colour to `colour`
    kBar,     // the memory bar: `fraction` full; nothing to press
    kText,    // a line to read (a warning); nothing to press
};

// What a row controls; `arg` says which tool, layer or recent colour.
enum class Control : uint8_t {
    kNone,
    kBack,
    kOpenPage,
    kOpenMenu,
    kRotationLock,
    kMovePanel,
    kTool,
    kBrushWidth,
    kBrushHeight,
    kBrushDepth,
    kBrushLock,
    kBrushShape,
    kBrushResponse,
    kBrushWeight,
    kHue,
    kSaturation,
    kValue,
    kRecentColour,
    kPickColour,  // the dropper: the next trigger press takes the colour at the tip
    kMirror,      // the selected layer's mirror plane: off, x, y, z through its centre
    kRadial,      // the selected layer's radial symmetry: copies about its vertical axis
    kNewLayerVoxelSize,
    kNewLayerDepth,
    kNewLayer,
    kLayer,
    kLayerSelect,
    kLayerVisible,
    kLayerVoxelSize,
    kLayerDepth,
    kLayerDelete,
    kUndo,
    kRedo,
    kSave,
    kOpen,
    kExport,
    kMemoryBar,
    kMemoryLine,
    kDominantHand,
    kPanelDistance,
    kPanelScale,
    kAnswer,  // arg: the answer's index
    kGrabTarget,
    kFreeTurn,
    kToolParam,  // arg: the parameter's index (its slot in the stroke's params)
    kResetView,
    kImportMesh,  // arg: the index in MenuContext::mesh_files
};

struct Element {
    ElementKind kind = ElementKind::kText;
    Control control = Control::kNone;
    uint32_t arg = 0;
    std::string key;    // stable path for tests and logs: "top/brush", "brush/width", "tools/add"
    std::string label;  // what is drawn
    bool enabled = true;
    std::string note;                  // why it is disabled (always set when !enabled), or a hint
    Page target = Page::kTop;          // kPage
    bool on = false;                   // kToggle
    std::vector<std::string> options;  // kChoice
    int choice = 0;
    float value = 0.0f, min = 0.0f, max = 1.0f, step = 0.1f;  // kSlider
    bool log_steps = false;                                   // kSlider: a step multiplies by `step`
    bool integer = false;                                     // kSlider: whole numbers
    const char* format = "%.3f";
    glm::vec4 colour{0.0f};  // kSwatch
    float fraction = 0.0f;   // kBar
};

enum class NavEvent : uint8_t { kUp, kDown, kLeft, kRight, kPress };
const char* to_string(NavEvent event);

enum class Severity : uint8_t { kInfo, kWarning, kError };

// A question that needs the artist's answer before PolyVox goes on (unsaved changes before quit
// or open, an autosaved painting to restore). `id` comes back in action::Answer.
struct Question {
    uint32_t id = 0;
    std::string text;
    std::vector<std::string> answers;
};

struct Toast {
    Severity severity = Severity::kInfo;
    std::string text;
    float remaining_s = 0.0f;
};

class Menu {
public:
    static constexpr size_t kMaxRecentColours = 8;
    static constexpr size_t kMaxToasts = 4;

    Menu();

    // What is true now. Keeps the focus on the same row where it can (clamped when a list shrank)
    // and leaves a Layer page whose layer is gone.
    void set_context(const MenuContext& context);
    const MenuContext& context() const { return context_; }

    MenuState state() const { return stack_.empty() ? MenuState::kInactive : MenuState::kActive; }
    Page page() const;
    std::optional<LayerId> page_layer() const;  // the layer a kLayer page is about
    std::vector<Page> path() const;             // top page first; empty when inactive
    const std::vector<Element>& elements() const { return elements_; }
    int focus() const;  // index into elements()
    const Element& focused() const { return elements_[size_t(focus())]; }
    std::string title() const;

    // Trackpad navigation: up/down move the focus (stopping at the ends); left/right adjust a slider
    // or choice, else left is Back and right opens a page; press activates the focused row.
    std::vector<Action> navigate(NavEvent event);
    // What a click (laser or mouse) on row `index` does: focuses it and presses it.
    std::vector<Action> activate(int index);
    // A slider dragged to `value` (clamped, rounded for integer sliders).
    std::vector<Action> set_value(int index, float value);
    void set_focus(int index);

    // Closes the tree (back to the inactive state), e.g. when painting starts. A question stays
    // open until it is answered.
    void close();
    // Opens the top page (the menu button), as pressing "Open menu" does; nothing when open.
    void open();

    // Opens the menu on a page that asks `question` (replacing one already asked); its answers
    // and Back (dismiss) come back as action::Answer.
    void ask(Question question);
    const std::optional<Question>& question() const { return question_; }
    // Answers the open question with answer `choice` (-1: dismissed), as a click on it would.
    std::vector<Action> answer_question(int choice) { return answer(choice); }

    // Short messages for warnings and errors the engine raises; the oldest go when there are too many.
    void toast(Severity severity, std::string text, float lifetime_s = 4.0f);
    void tick(float dt_s);
    const std::vector<Toast>& toasts() const { return toasts_; }

    // Adds a colour to the front of the recent colours (once; at most kMaxRecentColours). The menu
    // does this itself when the artist leaves the Colour page having changed the colour.
    void remember_colour(glm::vec4 colour);
    const std::vector<glm::vec4>& recent_colours() const { return recent_; }
    // The recent colours an opened painting saved (most recent first; at most kMaxRecentColours).
    void set_recent_colours(std::vector<glm::vec4> colours);

    // Settings for a new layer (the Layers page).
    float new_layer_voxel_size() const { return new_voxel_size_; }
    int new_layer_depth() const { return new_depth_; }

private:
    struct Frame {
        Page page;
        uint32_t arg = 0;
        int focus = 0;
    };
    void rebuild();
    void push(Page page, uint32_t arg);
    void pop();
    std::vector<Action> press(const Element& e);
    std::vector<Action> answer(int choice);
    std::vector<Action> adjust(const Element& e, int direction);
    std::vector<Action> apply_value(const Element& e, float value);
    std::vector<Action> set_brush(const Brush& brush);
    void build_page(Page page, uint32_t arg);
    const LayerInfo* layer(uint32_t id) const;
    void sync_hsv();

    MenuContext context_;
    std::optional<Question> question_;
    std::vector<Frame> stack_;  // empty: inactive
    int inactive_focus_ = 0;
    std::vector<Element> elements_;
    std::vector<Toast> toasts_;
    std::vector<glm::vec4> recent_;
    glm::vec3 hsv_{0.0f};
    glm::vec4 colour_on_entry_{0.0f};
    // Until the artist sets them, a new layer takes the selected layer's voxel size and depth.
    float new_voxel_size_ = 0.005f;
    int new_depth_ = 8;
    bool new_layer_set_ = false;
};

// Trackpad to NavEvents: a direction fires when the thumb enters it and repeats while held
// (after `repeat_delay_s`, every `repeat_interval_s`); a click fires kPress once.
// `direction` is input::HandMapping::pad (kNone/kCentre fire nothing).
class PadNavigator {
public:
    float repeat_delay_s = 0.45f;
    float repeat_interval_s = 0.15f;

    std::vector<NavEvent> update(input::PadDirection direction, bool click, float dt_s);

private:
    input::PadDirection held_ = input::PadDirection::kNone;
    float held_s_ = 0.0f;
    float next_repeat_s_ = 0.0f;
    bool clicked_ = false;
};

glm::vec3 rgb_to_hsv(glm::vec3 rgb);  // h in [0, 1)
glm::vec3 hsv_to_rgb(glm::vec3 hsv);

}  // namespace pv::ui
