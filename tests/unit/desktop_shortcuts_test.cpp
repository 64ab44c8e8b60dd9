// desktop_shortcuts_test.cpp — the desktop window's shortcut table (src/input/desktop_shortcuts.cpp)
// against the bindings the desktop issue asks for, written out here with GLFW's own key codes.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "polyvox/input/desktop_shortcuts.h"

namespace pv::input {
namespace {

using C = DesktopCommand;

struct Required {
    int key;
    int mods;
    C command;
    int tool;
    const char* keys;
};

const std::vector<Required> kRequired{
    {GLFW_KEY_Z, GLFW_MOD_CONTROL, C::kUndo, 0, "Ctrl+Z"},
    {GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT, C::kRedo, 0, "Ctrl+Shift+Z"},
    {GLFW_KEY_Y, GLFW_MOD_CONTROL, C::kRedo, 0, "Ctrl+Y"},
    {GLFW_KEY_S, GLFW_MOD_CONTROL, C::kSave, 0, "Ctrl+S"},
    {GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT, C::kSaveAs, 0, "Ctrl+Shift+S"},
    {GLFW_KEY_O, GLFW_MOD_CONTROL, C::kOpen, 0, "Ctrl+O"},
    {GLFW_KEY_N, GLFW_MOD_CONTROL, C::kNew, 0, "Ctrl+N"},
    {GLFW_KEY_F1, 0, C::kHelp, 0, "F1"},
    {GLFW_KEY_H, 0, C::kHelp, 0, "H"},
    {GLFW_KEY_F, 0, C::kFrame, 0, "F"},
    {GLFW_KEY_LEFT_BRACKET, 0, C::kBrushSmaller, 0, "["},
    {GLFW_KEY_RIGHT_BRACKET, 0, C::kBrushLarger, 0, "]"},
    {GLFW_KEY_1, 0, C::kTool, 1, "1"},
    {GLFW_KEY_2, 0, C::kTool, 2, "2"},
    {GLFW_KEY_3, 0, C::kTool, 3, "3"},
    {GLFW_KEY_4, 0, C::kTool, 4, "4"},
    {GLFW_KEY_5, 0, C::kTool, 5, "5"},
    {GLFW_KEY_6, 0, C::kTool, 6, "6"},
    {GLFW_KEY_7, 0, C::kTool, 7, "7"},
    {GLFW_KEY_8, 0, C::kTool, 8, "8"},
    {GLFW_KEY_9, 0, C::kTool, 9, "9"},
};

TEST(DesktopShortcuts, HeaderConstantsAreGlfws) {
    EXPECT_EQ(kModShift, GLFW_MOD_SHIFT);
    EXPECT_EQ(kModControl, GLFW_MOD_CONTROL);
    EXPECT_EQ(kModAlt, GLFW_MOD_ALT);
    EXPECT_EQ(kKeyEscape, GLFW_KEY_ESCAPE);
    EXPECT_EQ(kKeyF1, GLFW_KEY_F1);
}

TEST(DesktopShortcuts, RequiredBindingsExist) {
    for (const Required& r : kRequired) {
        SCOPED_TRACE(r.keys);
        const auto found = find_shortcut(r.key, r.mods);
        ASSERT_TRUE(found.has_value());
        EXPECT_EQ(found->command, r.command);
        EXPECT_EQ(found->tool, r.tool);
        EXPECT_EQ(found->key, r.key);
        EXPECT_EQ(found->mods, r.mods);
        EXPECT_STREQ(found->keys, r.keys) << "the help must show the keys that work";
        const auto table = desktop_shortcuts();
        EXPECT_TRUE(std::any_of(table.begin(), table.end(), [&](const Shortcut& s) {
            return s.key == r.key && s.mods == r.mods;
        })) << "find_shortcut found what the table does not list";
    }
}

TEST(DesktopShortcuts, NoTwoShareKeyAndModifiers) {
    std::set<std::pair<int, int>> seen;
    for (const Shortcut& s : desktop_shortcuts())
        EXPECT_TRUE(seen.insert({s.key, s.mods}).second) << s.keys << " is bound twice";
}

TEST(DesktopShortcuts, EveryShortcutFindsItself) {
    for (const Shortcut& s : desktop_shortcuts()) {
        SCOPED_TRACE(s.keys);
        const auto found = find_shortcut(s.key, s.mods);
        ASSERT_TRUE(found.has_value());
        EXPECT_EQ(found->command, s.command);
        EXPECT_EQ(found->tool, s.tool);
    }
}

TEST(DesktopShortcuts, LockKeysAreIgnored) {
    constexpr int kCapsLock = 0x10, kNumLock = 0x20;
    static_assert(GLFW_MOD_CAPS_LOCK == kCapsLock && GLFW_MOD_NUM_LOCK == kNumLock);
    for (const int lock : {kCapsLock, kNumLock, kCapsLock | kNumLock}) {
        SCOPED_TRACE(lock);
        const auto undo = find_shortcut(GLFW_KEY_Z, GLFW_MOD_CONTROL | lock);
        ASSERT_TRUE(undo.has_value());
        EXPECT_EQ(undo->command, C::kUndo);
        const auto redo = find_shortcut(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT | lock);
        ASSERT_TRUE(redo.has_value());
        EXPECT_EQ(redo->command, C::kRedo);
        const auto tool = find_shortcut(GLFW_KEY_3, lock);
        ASSERT_TRUE(tool.has_value());
        EXPECT_EQ(tool->tool, 3);
    }
}

TEST(DesktopShortcuts, ExtraModifiersFindNothing) {
    EXPECT_FALSE(find_shortcut(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_ALT).has_value());
    EXPECT_FALSE(find_shortcut(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT | GLFW_MOD_ALT).has_value());
    EXPECT_FALSE(find_shortcut(GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_ALT).has_value());
    EXPECT_FALSE(find_shortcut(GLFW_KEY_Z, 0).has_value()) << "Z alone is not undo";
    EXPECT_FALSE(find_shortcut(GLFW_KEY_H, GLFW_MOD_CONTROL).has_value()) << "Ctrl+H is not help";
    EXPECT_FALSE(find_shortcut(GLFW_KEY_1, GLFW_MOD_CONTROL).has_value()) << "Ctrl+1 is not a tool";
}

TEST(DesktopShortcuts, EveryShortcutIsDescribed) {
    for (const Shortcut& s : desktop_shortcuts()) {
        ASSERT_NE(s.keys, nullptr);
        ASSERT_NE(s.what, nullptr);
        EXPECT_GT(std::string(s.keys).size(), 0u);
        EXPECT_GT(std::string(s.what).size(), 0u) << s.keys;
        EXPECT_EQ((s.mods & ~(GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT)), 0) << s.keys;
        // The text names exactly the modifiers the binding needs.
        const std::string keys = s.keys;
        EXPECT_EQ(keys.find("Ctrl+") != std::string::npos, (s.mods & GLFW_MOD_CONTROL) != 0) << keys;
        EXPECT_EQ(keys.find("Shift+") != std::string::npos, (s.mods & GLFW_MOD_SHIFT) != 0) << keys;
        EXPECT_EQ(keys.find("Alt+") != std::string::npos, (s.mods & GLFW_MOD_ALT) != 0) << keys;
        if (s.command == C::kTool) {
            EXPECT_GE(s.tool, 1) << keys;
            EXPECT_LE(s.tool, 9) << keys;
        }
    }
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

TEST(DesktopShortcuts, MouseControlsNameTheRequiredGestures) {
    // Each entry's control may list alternatives separated by " / ".
    std::set<std::string> gestures;
    for (const MouseControl& m : desktop_mouse_controls()) {
        ASSERT_NE(m.control, nullptr);
        ASSERT_NE(m.what, nullptr);
        EXPECT_GT(std::string(m.what).size(), 0u) << m.control;
        std::string control = lower(m.control);
        for (size_t at; (at = control.find(" / ")) != std::string::npos; control.erase(0, at + 3))
            gestures.insert(control.substr(0, at));
        gestures.insert(control);
    }
    for (const char* wanted : {"left drag", "wheel", "ctrl+wheel", "shift+wheel", "middle drag"})
        EXPECT_EQ(gestures.count(wanted), 1u) << "the mouse help does not mention " << wanted;
}

}  // namespace
}  // namespace pv::input
