// desktop_shortcuts.h — the desktop window's keyboard shortcuts and mouse controls as one table:
// the window looks keys up in it, and the help overlay (F1 / H) and docs/desktop.md list it, so
// what is shown is always what works.
//
// Keys are GLFW key codes (layout-independent: US positions; printable keys are their upper-case
// ASCII code, so 'Z' and '[' are GLFW_KEY_Z and GLFW_KEY_LEFT_BRACKET).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace pv::input {

enum class DesktopCommand : uint8_t {
    kUndo,
    kRedo,
    kSave,
    kSaveAs,
    kOpen,
    kNew,
    kHelp,
    kFrame,
    kBrushSmaller,
    kBrushLarger,
    kTool,        // the tool numbered Shortcut::tool (1..9), in the tool folder's order
    kPickColour,  // the dropper: the next left click on the painting takes its colour
    kQuit,
};

// Modifier bits, as GLFW's (GLFW_MOD_SHIFT, _CONTROL, _ALT).
inline constexpr int kModShift = 0x1;
inline constexpr int kModControl = 0x2;
inline constexpr int kModAlt = 0x4;

inline constexpr int kKeyEscape = 256;  // GLFW_KEY_ESCAPE
inline constexpr int kKeyF1 = 290;      // GLFW_KEY_F1

struct Shortcut {
    int key = 0;
    int mods = 0;  // exactly these of shift, control, alt
    DesktopCommand command = DesktopCommand::kHelp;
    int tool = 0;           // kTool: 1..9
    const char* keys = "";  // as the help shows it: "Ctrl+Shift+Z"
    const char* what = "";
};

// Every keyboard shortcut.
std::span<const Shortcut> desktop_shortcuts();

// The shortcut for a key press with these modifiers (Caps and Num Lock ignored), if any.
std::optional<Shortcut> find_shortcut(int key, int mods);

// What the mouse does, for the help overlay: pairs of (control, what it does).
struct MouseControl {
    const char* control;
    const char* what;
};
std::span<const MouseControl> desktop_mouse_controls();

}  // namespace pv::input
