// painting_timeline.cpp — writes the painting session's timeline frame by frame: the head sways a
// little, the right hand paints (trigger pressed over a few frames, released at the end), the left
// thumb drives the menu on its trackpad (each step a touch of 4 frames and a lift of 4, so the
// PadNavigator sees every one and never repeats), exactly as an artist's controllers would.
#include "painting_timeline.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/ui/menu.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::bench {
namespace {

using json = nlohmann::json;

constexpr int kFrames = int(kTimelineSeconds * kTimelineFps);
constexpr float kTipOffset = 0.06f;  // controls.h's default: the tip ahead of the aim pose
constexpr int kPadFrames = 4;        // a trackpad touch or click, then as long lifted
constexpr int kMoveFrames = 20;      // from one stroke's end to the next one's start
constexpr float kPad = 0.9f;         // how far out the thumb touches the pad

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }
json quat(glm::quat q) { return {q.x, q.y, q.z, q.w}; }  // OpenXR order

// The menu's rows this timeline walks, looked up in the menu model itself (src/ui/menu.cpp) by
// their keys: a row added to a page (the View page moved Edit down one) must not make the
// timeline press another. Focus starts on row 0 of each page.
int row_of(const ui::Menu& menu, const std::string& key) {
    const std::vector<ui::Element>& rows = menu.elements();
    for (size_t i = 0; i < rows.size(); ++i)
        if (rows[i].key == key) return int(i);
    throw std::logic_error("the menu has no row \"" + key + "\" (painting_timeline.cpp walks it)");
}

struct MenuRows {
    int tools = 0, brush = 0, layers = 0, edit = 0;     // the top page
    int size = 0;                                       // Brush
    int undo = 0;                                       // Edit
    int new_layer = 0, new_depth = 0, first_layer = 0;  // Layers, with one layer
    int select = 0;                                     // a layer's page
};

MenuRows menu_rows() {
    ui::MenuContext c;
    c.tools = {"add"};
    c.tool = "add";
    c.layers.push_back(ui::LayerInfo{LayerId{1}, "canvas"});
    c.selected = LayerId{1};
    ui::Menu menu;
    menu.set_context(c);
    menu.open();
    MenuRows r;
    r.tools = row_of(menu, "top/tools");
    r.brush = row_of(menu, "top/brush");
    r.layers = row_of(menu, "top/layers");
    r.edit = row_of(menu, "top/edit");
    const auto on_page = [&](int top_row, const std::function<void()>& read) {
        menu.activate(top_row);
        read();
        menu.activate(0);  // Back
    };
    on_page(r.brush, [&] { r.size = row_of(menu, "brush/width"); });
    on_page(r.edit, [&] { r.undo = row_of(menu, "edit/undo"); });
    on_page(r.layers, [&] {
        r.new_layer = row_of(menu, "layers/new");
        r.new_depth = row_of(menu, "layers/new_depth");
        r.first_layer = row_of(menu, "layers/layer1");
        menu.activate(r.first_layer);
        r.select = row_of(menu, "layer/select");
        menu.activate(0);
    });
    return r;
}

class Writer {
public:
    PaintingTimeline out;
    const MenuRows rows = menu_rows();

    Writer() {
        tip_ = {0.15f, 1.2f, -0.6f};
        // Forward-right and a little down: the laser stays off the panel, which sits front-left.
        hand_q_ = glm::angleAxis(-0.35f, glm::vec3(0, 1, 0)) * glm::angleAxis(-0.3f, glm::vec3(1, 0, 0));
    }

    // One frame: a key when anything changed since the last one (step interpolation).
    void frame() {
        if (frame_ >= kFrames) throw std::logic_error("the painting timeline runs past 60 s");
        const double t = frame_ / kTimelineFps;
        json key = {{"t", t}};
        // The head sways a centimetre and looks down at the canvas, as a standing artist's does.
        const glm::vec3 head_p(0.01f * std::sin(float(t) * 0.9f), 1.6f + 0.005f * std::sin(float(t) * 1.3f),
                               0.1f);
        const glm::quat head_q = glm::angleAxis(0.05f * std::sin(float(t) * 0.5f), glm::vec3(0, 1, 0)) *
                                 glm::angleAxis(-0.45f, glm::vec3(1, 0, 0));
        key["head"] = {{"p", vec(head_p)}, {"q", quat(head_q)}};
        const json right = {
            {"grip", {{"p", vec(tip_ + hand_q_ * glm::vec3(0, 0, kTipOffset))}, {"q", quat(hand_q_)}}},
            {"trigger", trigger_}};
        if (right != last_right_) key["right"] = last_right_ = right;
        const json left = {{"grip", {{"p", vec({-0.25f, 1.1f, -0.3f})}, {"q", quat({1, 0, 0, 0})}}},
                           {"trackpad", {pad_.x, pad_.y}},
                           {"trackpad_touch", touch_},
                           {"trackpad_click", click_}};
        if (left != last_left_) key["left"] = last_left_ = left;
        keys_.push_back(std::move(key));
        ++frame_;
    }
    void idle(int frames) {
        for (int k = 0; k < frames; ++k) frame();
    }
    void idle_until(double seconds) {
        while (frame_ < int(seconds * kTimelineFps)) frame();
    }

    // ---- the painting hand

    // Moves the tip to `to` with the trigger up, easing in and out.
    void move_to(glm::vec3 to) {
        const glm::vec3 from = tip_;
        for (int k = 1; k <= kMoveFrames; ++k) {
            const float s = float(k) / kMoveFrames;
            tip_ = glm::mix(from, to, s * s * (3 - 2 * s));
            frame();
        }
    }
    // A stroke from `a` to `b` with `waves` wiggles of `amp` metres along `across`, over `seconds`.
    void stroke(glm::vec3 a, glm::vec3 b, glm::vec3 across, float amp, float waves, double seconds) {
        move_to(a);
        focus_.clear();  // the stroke's first frame closes the menu (PaintingSession::frame)
        if (used_.insert(tool_).second) out.events.push_back({TimelineEvent::kFirstUseOfTool, frame_, tool_});
        ++out.strokes;
        const int n = int(seconds * kTimelineFps);
        for (int k = 0; k < n; ++k) {
            const float s = float(k) / float(n - 1);
            tip_ = glm::mix(a, b, s) + across * (amp * std::sin(6.2831853f * waves * s));
            trigger_ = std::min(1.0f, 0.6f + 0.2f * float(k));  // pressed over three frames
            frame();
        }
        trigger_ = 0.0f;
        frame();
    }

    // ---- the menu, on the left trackpad

    int nav(glm::vec2 direction) {
        const int fired = frame_;
        pad_ = direction * kPad, touch_ = true;
        idle(kPadFrames);
        pad_ = glm::vec2(0.0f), touch_ = false;
        idle(kPadFrames);
        return fired;
    }
    int down(int n = 1) {
        int f = frame_;
        for (int k = 0; k < n; ++k) f = nav({0, -1});
        if (!focus_.empty()) focus_.back() += n;
        return f;
    }
    int up(int n) {
        int f = frame_;
        for (int k = 0; k < n; ++k) f = nav({0, 1});
        if (!focus_.empty()) focus_.back() -= n;
        return f;
    }
    int sideways(int n) {  // right for n > 0
        int f = frame_;
        for (int k = 0; k < std::abs(n); ++k) f = nav({n > 0 ? 1.0f : -1.0f, 0});
        return f;
    }
    int press() {
        const int fired = frame_;
        click_ = touch_ = true;
        idle(kPadFrames);
        click_ = touch_ = false;
        idle(kPadFrames);
        return fired;
    }
    // Presses the focused row, which opens a page (focus on its Back row).
    void enter() {
        press();
        focus_.push_back(0);
    }
    // Back to the closed menu (a stroke closes it too): Back on every open page, the top one last.
    void close_menu() {
        while (!focus_.empty()) {
            up(focus_.back());
            press();
            focus_.pop_back();
        }
    }
    // From the closed menu (focus on "Open menu") to a top-level page.
    void open_page(int row) {
        close_menu();
        enter();
        down(row);
        enter();
    }

    void resize_brush(int steps) {
        open_page(rows.brush);
        down(rows.size);
        sideways(steps);  // each step multiplies the tip by 1.2
    }
    void set_tool(const std::string& name) {
        open_page(rows.tools);
        // The Tools page lists the tool files in sorted order, rows 1..: the row follows the folder.
        const std::vector<ToolInfo> tools = list_tools();
        int row = 1;
        while (size_t(row - 1) < tools.size() && tools[size_t(row - 1)].name != name) ++row;
        if (size_t(row - 1) == tools.size())
            throw std::logic_error("the timeline sets a tool that is not in kernels/tools: " + name);
        down(row);
        out.events.push_back({TimelineEvent::kSetTool, press(), name});
        tool_ = name;
    }
    void undo() {
        open_page(rows.edit);
        down(rows.undo);
        out.events.push_back({TimelineEvent::kUndo, press(), "undo"});
    }
    // A new layer of depth 8 (the menu's default is 10): centred in front of the head; selected.
    void new_layer() {
        open_page(rows.layers);
        down(rows.new_depth);
        sideways(-2);
        up(rows.new_depth - rows.new_layer);
        out.events.push_back({TimelineEvent::kNewLayer, press(), "new layer"});
    }
    void select_layer(int index) {
        open_page(rows.layers);
        down(rows.first_layer + index);
        enter();
        down(rows.select);
        out.events.push_back({TimelineEvent::kSelectLayer, press(), "layer " + std::to_string(index)});
    }

    std::string finish() {
        idle_until(kTimelineSeconds);
        out.frames = frame_;
        json file = {{"comment",
                      "tests/bench/painting_timeline.cpp: 60 s of painting at 90 Hz for "
                      "bench_painting_session (strokes of several sizes, paint, undo, remove, a new layer, "
                      "a layer switch). Written by the benchmark; replay with polyvox replay FILE --fps 90."},
                     {"interpolation", "step"},
                     {"keys", std::move(keys_)}};
        return file.dump();
    }

private:
    json keys_ = json::array();
    json last_right_, last_left_;
    int frame_ = 0;
    glm::vec3 tip_;
    glm::quat hand_q_;
    float trigger_ = 0.0f;
    glm::vec2 pad_{0.0f};
    bool touch_ = false, click_ = false;
    std::string tool_ = "add";
    std::set<std::string> used_;
    std::vector<int> focus_;  // the focused row of each open menu page, the top page first
};

}  // namespace

const char* to_string(TimelineEvent::Kind kind) {
    switch (kind) {
        case TimelineEvent::kUndo:
            return "undo";
        case TimelineEvent::kNewLayer:
            return "new layer";
        case TimelineEvent::kSelectLayer:
            return "select layer";
        case TimelineEvent::kSetTool:
            return "set tool";
        case TimelineEvent::kFirstUseOfTool:
            return "first use of a tool";
    }
    return "?";
}

PaintingTimeline painting_timeline() {
    Writer w;
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    w.idle(45);
    // Detail: r = 2 voxels (the default 2 cm tip), short squiggles.
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a(0.08f + 0.03f * float(i), 1.05f + 0.06f * float(i), -0.62f);
        w.stroke(a, a + glm::vec3(0.12f, 0.03f, 0.0f), y, 0.015f, 2.0f, 1.2);
    }
    w.resize_brush(4);  // r = 4
    for (int i = 0; i < 2; ++i) {
        const glm::vec3 a(0.1f, 1.3f + 0.05f * float(i), -0.6f);
        w.stroke(a, a + glm::vec3(0.2f, -0.02f, -0.04f), y, 0.02f, 1.5f, 1.5);
    }
    w.resize_brush(4);  // r = 8.6
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 a(0.08f, 1.0f + 0.1f * float(i), -0.65f);
        w.stroke(a, a + glm::vec3(0.3f, 0.05f, 0.0f), z, 0.03f, 1.0f, 1.8);
    }
    w.set_tool("paint");  // recolour across the medium strokes
    w.stroke({0.2f, 0.95f, -0.65f}, {0.22f, 1.3f, -0.65f}, x, 0.04f, 1.5f, 2.0);
    w.set_tool("add");
    w.resize_brush(4);  // r = 18
    w.stroke({0.1f, 1.45f, -0.7f}, {0.4f, 1.5f, -0.75f}, y, 0.03f, 1.0f, 2.5);
    w.stroke({0.4f, 0.9f, -0.75f}, {0.15f, 0.85f, -0.7f}, y, 0.03f, 1.0f, 2.5);
    w.resize_brush(3);  // r = 31
    w.stroke({0.15f, 1.15f, -0.85f}, {0.4f, 1.2f, -0.85f}, y, 0.04f, 0.5f, 2.5);
    w.undo();  // the r = 31 stroke
    w.idle(30);
    w.set_tool("remove");
    w.resize_brush(-3);  // r = 18: carve a groove through the large strokes
    w.stroke({0.1f, 1.47f, -0.62f}, {0.42f, 1.5f, -0.68f}, z, 0.02f, 1.0f, 2.0);
    w.set_tool("add");
    w.new_layer();
    w.resize_brush(-8);  // r = 4
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a(0.12f + 0.04f * float(i), 1.25f + 0.05f * float(i), -0.5f);
        w.stroke(a, a + glm::vec3(0.1f, 0.1f, -0.02f), x, 0.015f, 2.0f, 1.3);
    }
    w.resize_brush(4);  // r = 8.6
    w.select_layer(0);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 a(0.1f, 0.75f + 0.07f * float(i), -0.7f);
        w.stroke(a, a + glm::vec3(0.28f, 0.0f, 0.05f), y, 0.025f, 1.0f, 1.6);
    }
    std::string text = w.finish();
    PaintingTimeline t = std::move(w.out);
    t.json = std::move(text);
    return t;
}

}  // namespace pv::bench
