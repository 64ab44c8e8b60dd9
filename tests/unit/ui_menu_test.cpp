// The menu model driven by trackpad events alone: states, pages, Back, locks, values, disabled
// elements, toasts, and that every element of the tree can be reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "polyvox/ui/menu.h"

namespace pv::ui {
namespace {

using E = NavEvent;

MenuContext context() {
    MenuContext c;
    c.tools = {"add", "paint", "remove", "smooth"};
    c.tool = "add";
    c.layers = {{LayerId{1}, "base", true, 0.005f, 10}, {LayerId{7}, "detail", false, 0.002f, 9}};
    c.selected = LayerId{1};
    c.memory.capacity_bytes = 200u << 20;
    c.memory.used_bytes = 50u << 20;
    c.memory.heap_sets = 32;
    return c;
}

Menu menu_with(const MenuContext& c = context()) {
    Menu m;
    m.set_context(c);
    return m;
}

std::vector<Action> run(Menu& m, std::initializer_list<NavEvent> events) {
    std::vector<Action> all;
    for (NavEvent e : events) {
        std::vector<Action> a = m.navigate(e);
        all.insert(all.end(), a.begin(), a.end());
    }
    return all;
}

// Focuses the row with `key` using Up and Down only; fails the test when it cannot.
void focus_key(Menu& m, const std::string& key) {
    for (size_t i = 0; i < m.elements().size() + 1; ++i) m.navigate(E::kUp);
    for (size_t i = 0; i <= m.elements().size(); ++i) {
        if (m.focused().key == key) return;
        m.navigate(E::kDown);
    }
    ADD_FAILURE() << "no row " << key << " on page " << to_string(m.page());
}

std::vector<Action> press_key(Menu& m, const std::string& key) {
    focus_key(m, key);
    return m.navigate(E::kPress);
}

template <typename T>
const T& only(const std::vector<Action>& actions) {
    EXPECT_EQ(actions.size(), 1u);
    static const T none{};
    if (actions.size() != 1 || !std::holds_alternative<T>(actions[0])) {
        ADD_FAILURE() << "expected one action of the wanted type, got "
                      << (actions.empty() ? std::string("none") : describe(actions[0]));
        return none;
    }
    return std::get<T>(actions[0]);
}

TEST(UiMenu, StartsInactiveWithOpenRotationLockAndMove) {
    Menu m = menu_with();
    EXPECT_EQ(m.state(), MenuState::kInactive);
    ASSERT_EQ(m.elements().size(), 3u);
    EXPECT_EQ(m.elements()[0].key, "inactive/open_menu");
    EXPECT_EQ(m.elements()[1].key, "inactive/rotation_lock");
    EXPECT_EQ(m.elements()[2].key, "inactive/move_panel");
    EXPECT_EQ(m.focus(), 0);
}

TEST(UiMenu, PressOpensTheTopPageAndBackAtTheTopGoesInactive) {
    Menu m = menu_with();
    EXPECT_TRUE(run(m, {E::kPress}).empty());
    EXPECT_EQ(m.state(), MenuState::kActive);
    EXPECT_EQ(m.page(), Page::kTop);
    EXPECT_EQ(m.elements()[0].kind, ElementKind::kBack);
    EXPECT_EQ(m.focus(), 0);
    run(m, {E::kPress});  // Back on the top page
    EXPECT_EQ(m.state(), MenuState::kInactive);
    EXPECT_TRUE(m.path().empty());
}

TEST(UiMenu, EveryPageStartsWithBack) {
    Menu m = menu_with();
    run(m, {E::kPress});
    for (const Element& e : std::vector<Element>(m.elements())) {
        if (e.kind != ElementKind::kPage) continue;
        Menu sub = m;
        press_key(sub, e.key);
        ASSERT_NE(sub.page(), Page::kTop) << e.key;
        EXPECT_EQ(sub.elements()[0].kind, ElementKind::kBack) << e.key;
        sub.navigate(E::kUp);
        sub.navigate(E::kPress);
        EXPECT_EQ(sub.page(), Page::kTop) << "Back on " << e.key << " returns to the top page";
    }
}

TEST(UiMenu, DownAndPressReachTheToolsPageAndSetATool) {
    Menu m = menu_with();
    // Open, then Back, Rotation lock, Move panel, Tools.
    run(m, {E::kPress, E::kDown, E::kDown, E::kDown});
    EXPECT_EQ(m.focused().key, "top/tools");
    run(m, {E::kPress});
    EXPECT_EQ(m.page(), Page::kTools);
    ASSERT_EQ(m.elements().size(), 5u);  // Back + four tools
    EXPECT_EQ(m.elements()[1].key, "tools/add");
    EXPECT_NE(m.elements()[1].label.find("(current)"), std::string::npos);
    const std::vector<Action> a = run(m, {E::kDown, E::kDown, E::kPress});
    EXPECT_EQ(only<action::SetTool>(a).name, "paint");
    EXPECT_NE(m.elements()[2].label.find("(current)"), std::string::npos)
        << "shown before the engine confirms";
    // Left on a button is Back, and the top page remembers its focus.
    run(m, {E::kLeft});
    EXPECT_EQ(m.page(), Page::kTop);
    EXPECT_EQ(m.focused().key, "top/tools");
}

TEST(UiMenu, FocusStopsAtTheEnds) {
    Menu m = menu_with();
    run(m, {E::kUp, E::kUp});
    EXPECT_EQ(m.focus(), 0);
    run(m, {E::kDown, E::kDown, E::kDown, E::kDown, E::kDown});
    EXPECT_EQ(m.focus(), 2);
}

TEST(UiMenu, RotationLockTogglesInBothStates) {
    Menu m = menu_with();
    EXPECT_TRUE(only<action::SetRotationLock>(press_key(m, "inactive/rotation_lock")).on);
    EXPECT_TRUE(m.focused().on);
    EXPECT_NE(m.focused().label.find(": on"), std::string::npos);
    EXPECT_FALSE(only<action::SetRotationLock>(m.navigate(E::kPress)).on);
    press_key(m, "inactive/open_menu");
    EXPECT_TRUE(only<action::SetRotationLock>(press_key(m, "top/rotation_lock")).on);
    // The engine's next context is the truth: it says off, so the row says off.
    MenuContext c = context();
    c.settings.rotation_lock = false;
    m.set_context(c);
    EXPECT_FALSE(m.focused().on);
    EXPECT_EQ(m.focused().key, "top/rotation_lock");
}

TEST(UiMenu, MovePanelAsksForTheMoveMode) {
    Menu m = menu_with();
    only<action::MovePanel>(press_key(m, "inactive/move_panel"));
    press_key(m, "inactive/open_menu");
    only<action::MovePanel>(press_key(m, "top/move_panel"));
}

// Walks the whole tree with Up, Down, Press and Left only, collecting every row's key.
void walk(Menu m, std::set<std::string>& seen, int depth) {
    ASSERT_LT(depth, 6) << "the tree is deeper than expected";
    const size_t n = m.elements().size();
    for (size_t i = 0; i < n + 1; ++i) m.navigate(E::kUp);
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(m.focus(), int(i));
        seen.insert(m.focused().key);
        const Element e = m.focused();
        if (e.kind == ElementKind::kPage) {
            Menu sub = m;
            sub.navigate(E::kPress);
            EXPECT_NE(sub.page(), m.page()) << e.key << " opens a page";
            walk(sub, seen, depth + 1);
        }
        m.navigate(E::kDown);
    }
}

TEST(UiMenu, EveryElementIsReachableByTheTrackpadAlone) {
    MenuContext c = context();
    c.memory.level = MemoryLevel::kLow;
    Menu m = menu_with(c);
    m.remember_colour({1, 0, 0, 1});
    std::set<std::string> seen;
    walk(m, seen, 0);  // inactive
    m.navigate(E::kPress);
    walk(m, seen, 0);  // the tree
    const std::vector<std::string> expected = {"inactive/open_menu",
                                               "inactive/rotation_lock",
                                               "inactive/move_panel",
                                               "top/back",
                                               "top/rotation_lock",
                                               "top/move_panel",
                                               "top/tools",
                                               "top/brush",
                                               "top/layers",
                                               "top/edit",
                                               "top/file",
                                               "top/memory",
                                               "top/settings",
                                               "tools/add",
                                               "tools/paint",
                                               "tools/remove",
                                               "tools/smooth",
                                               "brush/lock",
                                               "brush/width",
                                               "brush/height",
                                               "brush/depth",
                                               "brush/shape",
                                               "brush/response",
                                               "brush/weight",
                                               "brush/colour",
                                               "colour/hue",
                                               "colour/saturation",
                                               "colour/value",
                                               "colour/recent0",
                                               "layers/new",
                                               "layers/new_voxel_size",
                                               "layers/new_depth",
                                               "layers/layer1",
                                               "layers/layer7",
                                               "layer/select",
                                               "layer/visible",
                                               "layer/voxel_size",
                                               "layer/depth",
                                               "layer/delete",
                                               "edit/undo",
                                               "edit/redo",
                                               "file/save",
                                               "file/open",
                                               "file/export",
                                               "memory/bar",
                                               "memory/sets",
                                               "memory/low",
                                               "settings/rotation_lock",
                                               "settings/dominant_hand",
                                               "settings/distance",
                                               "settings/scale"};
    for (const std::string& key : expected) EXPECT_TRUE(seen.count(key)) << key << " is not reachable";
}

TEST(UiMenu, EditAndFileEntriesActTheLayerDepthIsDisabledAndSaysWhy) {
    Menu m = menu_with();
    run(m, {E::kPress});
    press_key(m, "top/edit");
    only<action::Undo>(press_key(m, "edit/undo"));
    only<action::Redo>(press_key(m, "edit/redo"));
    run(m, {E::kLeft});
    press_key(m, "top/file");
    only<action::Save>(press_key(m, "file/save"));
    only<action::Open>(press_key(m, "file/open"));
    only<action::Export>(press_key(m, "file/export"));
    run(m, {E::kLeft});
    press_key(m, "top/layers");
    press_key(m, "layers/layer7");
    focus_key(m, "layer/depth");
    EXPECT_FALSE(m.focused().enabled);
    EXPECT_NE(m.focused().note.find("depth"), std::string::npos) << m.focused().note;
    EXPECT_TRUE(m.navigate(E::kRight).empty()) << "a disabled slider must not pretend to work";
}

TEST(UiMenu, LockedBrushExtentScalesAllThreeSeparateOnlyOne) {
    MenuContext c = context();
    c.brush.extent = {0.05f, 0.10f, 0.02f};
    Menu m = menu_with(c);
    run(m, {E::kPress});
    press_key(m, "top/brush");
    focus_key(m, "brush/width");
    Brush b = only<action::SetBrush>(m.navigate(E::kRight)).brush;
    EXPECT_NEAR(b.extent.x, 0.06f, 1e-5f);
    EXPECT_NEAR(b.extent.y, 0.12f, 1e-5f);
    EXPECT_NEAR(b.extent.z, 0.024f, 1e-5f);

    b = only<action::SetBrush>(press_key(m, "brush/lock")).brush;
    EXPECT_FALSE(b.extent_locked);
    focus_key(m, "brush/height");
    b = only<action::SetBrush>(m.navigate(E::kLeft)).brush;
    EXPECT_NEAR(b.extent.x, 0.06f, 1e-5f);
    EXPECT_NEAR(b.extent.y, 0.10f, 1e-5f);
    EXPECT_NEAR(b.extent.z, 0.024f, 1e-5f);
    EXPECT_EQ(m.page(), Page::kBrush) << "left on a slider adjusts it, it is not Back";

    focus_key(m, "brush/shape");
    EXPECT_EQ(only<action::SetBrush>(m.navigate(E::kRight)).brush.shape, TipShape::kBox);
    EXPECT_EQ(only<action::SetBrush>(m.navigate(E::kPress)).brush.shape, TipShape::kEllipsoid);
    focus_key(m, "brush/response");
    EXPECT_EQ(only<action::SetBrush>(m.navigate(E::kLeft)).brush.response, WeightResponse::kConstant);
    focus_key(m, "brush/weight");
    EXPECT_NEAR(only<action::SetBrush>(m.navigate(E::kLeft)).brush.weight, 0.95f, 1e-5f);
    // At the top of its range a slider stays and asks for nothing.
    for (int i = 0; i < 3; ++i) m.navigate(E::kRight);
    EXPECT_TRUE(m.navigate(E::kRight).empty());
}

TEST(UiMenu, HsvChangesTheColourAndLeavingRemembersIt) {
    MenuContext c = context();
    c.brush.colour = {1.0f, 0.0f, 0.0f, 1.0f};  // hue 0
    Menu m = menu_with(c);
    run(m, {E::kPress});
    press_key(m, "top/brush");
    press_key(m, "brush/colour");
    EXPECT_EQ(m.page(), Page::kColour);
    focus_key(m, "colour/hue");
    for (int i = 0; i < 11; ++i) m.navigate(E::kRight);  // +110 degrees
    std::vector<Action> a = m.navigate(E::kRight);       // 120: pure green
    const glm::vec4 green = only<action::SetBrush>(a).brush.colour;
    EXPECT_NEAR(green.r, 0.0f, 1e-4f);
    EXPECT_NEAR(green.g, 1.0f, 1e-4f);
    EXPECT_NEAR(green.b, 0.0f, 1e-4f);
    EXPECT_TRUE(m.recent_colours().empty());
    run(m, {E::kUp, E::kUp, E::kUp, E::kPress});  // Back
    EXPECT_EQ(m.page(), Page::kBrush);
    ASSERT_EQ(m.recent_colours().size(), 1u);
    EXPECT_NEAR(m.recent_colours()[0].g, 1.0f, 1e-4f);

    // A recent colour's swatch sets the brush colour back to it.
    c.brush.colour = {0.0f, 0.0f, 1.0f, 1.0f};
    m.set_context(c);
    press_key(m, "brush/colour");
    a = press_key(m, "colour/recent0");
    EXPECT_NEAR(only<action::SetBrush>(a).brush.colour.g, 1.0f, 1e-4f);
}

TEST(UiMenu, LayersNewSelectHideDeleteAndLeaveAGoneLayer) {
    Menu m = menu_with();
    run(m, {E::kPress});
    press_key(m, "top/layers");
    focus_key(m, "layers/new_depth");
    EXPECT_TRUE(m.navigate(E::kRight).empty()) << "new-layer settings are the menu's own";
    const action::NewLayer nl = only<action::NewLayer>(press_key(m, "layers/new"));
    EXPECT_EQ(nl.depth, 11);
    EXPECT_FLOAT_EQ(nl.voxel_size, 0.005f);

    EXPECT_NE(std::find_if(m.elements().begin(), m.elements().end(),
                           [](const Element& e) { return e.label.find("(hidden)") != std::string::npos; }),
              m.elements().end());
    press_key(m, "layers/layer7");
    EXPECT_EQ(m.page(), Page::kLayer);
    EXPECT_EQ(m.page_layer()->value, 7u);
    EXPECT_EQ(only<action::SelectLayer>(press_key(m, "layer/select")).layer.value, 7u);
    const action::SetLayerVisible v = only<action::SetLayerVisible>(press_key(m, "layer/visible"));
    EXPECT_EQ(v.layer.value, 7u);
    EXPECT_TRUE(v.visible);
    focus_key(m, "layer/voxel_size");
    EXPECT_NEAR(only<action::SetLayerVoxelSize>(m.navigate(E::kRight)).voxel_size, 0.0025f, 1e-6f);
    focus_key(m, "layer/depth");
    EXPECT_FALSE(m.focused().enabled);
    EXPECT_TRUE(m.navigate(E::kRight).empty());

    EXPECT_EQ(only<action::DeleteLayer>(press_key(m, "layer/delete")).layer.value, 7u);
    EXPECT_EQ(m.page(), Page::kLayers);

    // The engine removes a layer while its page is open: the menu goes back to the list.
    press_key(m, "layers/layer1");
    MenuContext c = context();
    c.layers.erase(c.layers.begin());
    m.set_context(c);
    EXPECT_EQ(m.page(), Page::kLayers);
}

TEST(UiMenu, MemoryPageShowsTheBarAndWarnings) {
    MenuContext c = context();
    c.memory.level = MemoryLevel::kCritical;
    c.memory.needs_balancing = true;
    Menu m = menu_with(c);
    run(m, {E::kPress});
    press_key(m, "top/memory");
    focus_key(m, "memory/bar");
    EXPECT_EQ(m.focused().kind, ElementKind::kBar);
    EXPECT_NEAR(m.focused().fraction, 0.25f, 1e-6f);
    EXPECT_NE(m.focused().label.find("50.0 MiB of 200.0 MiB"), std::string::npos) << m.focused().label;
    focus_key(m, "memory/critical");
    EXPECT_NE(m.focused().label.find("critical"), std::string::npos);
    focus_key(m, "memory/balance");

    c.memory.level = MemoryLevel::kOk;
    c.memory.needs_balancing = false;
    c.history_entries = 12;
    c.history_bytes = 3u << 20;
    c.history_max_bytes = 256u << 20;
    m.set_context(c);
    focus_key(m, "memory/ok");
    focus_key(m, "memory/history");
    EXPECT_NE(m.focused().label.find("12 steps, 3.0 MiB of 256.0 MiB"), std::string::npos)
        << m.focused().label;
}

TEST(UiMenu, SettingsPageAsksForHandDistanceAndScale) {
    Menu m = menu_with();
    run(m, {E::kPress});
    press_key(m, "top/settings");
    focus_key(m, "settings/dominant_hand");
    EXPECT_EQ(only<action::SetDominantHand>(m.navigate(E::kRight)).hand, input::Hand::kLeft);
    focus_key(m, "settings/distance");
    const std::vector<Action> a = m.navigate(E::kRight);
    EXPECT_NEAR(only<action::SetPanelDistance>(a).metres, 0.65f, 1e-5f);
    PanelSettings s;
    EXPECT_TRUE(apply(a[0], s));
    EXPECT_NEAR(s.distance, 0.65f, 1e-5f);
    focus_key(m, "settings/scale");
    EXPECT_NEAR(only<action::SetPanelScale>(m.navigate(E::kLeft)).scale, 0.9f, 1e-5f);
    EXPECT_FALSE(apply(action::SetTool{"add"}, s));
}

TEST(UiMenu, ShrinkingListsClampTheFocus) {
    Menu m = menu_with();
    run(m, {E::kPress});
    press_key(m, "top/tools");
    focus_key(m, "tools/smooth");
    MenuContext c = context();
    c.tools = {"add"};
    m.set_context(c);
    EXPECT_EQ(m.focused().key, "tools/add");
}

TEST(UiMenu, ToastsExpireAndTheOldestGoFirst) {
    Menu m;
    m.toast(Severity::kWarning, "memory low", 1.0f);
    m.tick(0.5f);
    ASSERT_EQ(m.toasts().size(), 1u);
    m.tick(0.6f);
    EXPECT_TRUE(m.toasts().empty());
    for (int i = 0; i < 6; ++i) m.toast(Severity::kError, "tool failed " + std::to_string(i));
    ASSERT_EQ(m.toasts().size(), Menu::kMaxToasts);
    EXPECT_EQ(m.toasts().front().text, "tool failed 2");
}

TEST(UiMenu, PadNavigatorFiresOnEntryRepeatsAndPressesOnce) {
    using D = input::PadDirection;
    PadNavigator pad;
    EXPECT_EQ(pad.update(D::kUp, false, 0.0f), std::vector<NavEvent>{E::kUp});
    EXPECT_TRUE(pad.update(D::kUp, false, 0.3f).empty());
    EXPECT_EQ(pad.update(D::kUp, false, 0.2f), std::vector<NavEvent>{E::kUp});  // 0.5 s: first repeat
    EXPECT_EQ(pad.update(D::kUp, false, 0.3f), (std::vector<NavEvent>{E::kUp, E::kUp}));
    EXPECT_TRUE(pad.update(D::kCentre, false, 0.1f).empty());
    EXPECT_EQ(pad.update(D::kLeft, false, 0.1f), std::vector<NavEvent>{E::kLeft});
    EXPECT_EQ(pad.update(D::kCentre, true, 0.1f), std::vector<NavEvent>{E::kPress});
    EXPECT_TRUE(pad.update(D::kUp, true, 0.1f).empty()) << "a held click is one press, and no step";
    EXPECT_TRUE(pad.update(D::kNone, false, 0.1f).empty());
    EXPECT_EQ(pad.update(D::kDown, false, 0.1f), std::vector<NavEvent>{E::kDown});
}

TEST(UiMenu, HsvRoundTrip) {
    for (glm::vec3 rgb :
         {glm::vec3(0.9f, 0.55f, 0.2f), glm::vec3(0.1f, 0.2f, 0.8f), glm::vec3(0.3f, 0.9f, 0.4f)}) {
        const glm::vec3 back = hsv_to_rgb(rgb_to_hsv(rgb));
        EXPECT_NEAR(back.r, rgb.r, 1e-5f);
        EXPECT_NEAR(back.g, rgb.g, 1e-5f);
        EXPECT_NEAR(back.b, rgb.b, 1e-5f);
    }
}

TEST(UiMenu, AQuestionWaitsForItsAnswerAndBackDismissesIt) {
    Menu m = menu_with();
    m.ask({7, "Unsaved changes.", {"Save and quit", "Quit without saving", "Cancel"}});
    EXPECT_EQ(m.page(), Page::kQuestion);
    EXPECT_EQ(m.focused().key, "question/answer0") << "the first answer has the focus";
    m.close();  // painting started: a question stays
    EXPECT_EQ(m.page(), Page::kQuestion);
    run(m, {E::kDown});
    const action::Answer a = only<action::Answer>(m.navigate(E::kPress));
    EXPECT_EQ(a.question, 7u);
    EXPECT_EQ(a.choice, 1);
    EXPECT_EQ(m.state(), MenuState::kInactive);
    EXPECT_FALSE(m.question());

    m.ask({8, "Restore?", {"Restore", "Discard"}});
    const action::Answer dismissed = only<action::Answer>(m.navigate(E::kLeft));
    EXPECT_EQ(dismissed.question, 8u);
    EXPECT_EQ(dismissed.choice, -1);
}

}  // namespace
}  // namespace pv::ui
