#include "polyvox/input/desktop_shortcuts.h"

#include <array>

namespace pv::input {
namespace {

using C = DesktopCommand;

constexpr Shortcut tool_key(int n, const char* keys) {
    return {'0' + n, 0, C::kTool, n, keys, "the tool numbered so on the Tools bar"};
}

constexpr std::array kShortcuts{
    Shortcut{'Z', kModControl, C::kUndo, 0, "Ctrl+Z", "undo"},
    Shortcut{'Z', kModControl | kModShift, C::kRedo, 0, "Ctrl+Shift+Z", "redo"},
    Shortcut{'Y', kModControl, C::kRedo, 0, "Ctrl+Y", "redo"},
    Shortcut{'S', kModControl, C::kSave, 0, "Ctrl+S", "save the painting"},
    Shortcut{'S', kModControl | kModShift, C::kSaveAs, 0, "Ctrl+Shift+S", "save under a new name"},
    Shortcut{'O', kModControl, C::kOpen, 0, "Ctrl+O", "open a painting from the sketchbook"},
    Shortcut{'N', kModControl, C::kNew, 0, "Ctrl+N", "a new painting"},
    Shortcut{kKeyF1, 0, C::kHelp, 0, "F1", "show or hide this help"},
    Shortcut{'H', 0, C::kHelp, 0, "H", "show or hide this help"},
    Shortcut{'F', 0, C::kFrame, 0, "F", "frame the painting"},
    Shortcut{'[', 0, C::kBrushSmaller, 0, "[", "smaller brush"},
    Shortcut{']', 0, C::kBrushLarger, 0, "]", "larger brush"},
    Shortcut{'I', 0, C::kPickColour, 0, "I", "pick a colour from the painting (then click it)"},
    tool_key(1, "1"),
    tool_key(2, "2"),
    tool_key(3, "3"),
    tool_key(4, "4"),
    tool_key(5, "5"),
    tool_key(6, "6"),
    tool_key(7, "7"),
    tool_key(8, "8"),
    tool_key(9, "9"),
    Shortcut{kKeyEscape, 0, C::kQuit, 0, "Esc", "close a dialog; else quit (asks when unsaved)"},
};

constexpr std::array kMouse{
    MouseControl{"Left drag", "paint with the tool (on the surface under the cursor)"},
    MouseControl{"Shift+left drag", "a straight line from the press to the release"},
    MouseControl{"Middle drag / Alt+left drag", "orbit the camera"},
    MouseControl{"Shift+middle drag", "pan the camera"},
    MouseControl{"Wheel", "zoom towards the cursor"},
    MouseControl{"Ctrl+wheel", "brush size"},
    MouseControl{"Shift+wheel", "brush strength"},
    MouseControl{"Alt+wheel", "painting plane nearer / farther (where no surface is under the cursor)"},
};

}  // namespace

std::span<const Shortcut> desktop_shortcuts() { return kShortcuts; }

std::span<const MouseControl> desktop_mouse_controls() { return kMouse; }

std::optional<Shortcut> find_shortcut(int key, int mods) {
    const int wanted = mods & (kModShift | kModControl | kModAlt);
    for (const Shortcut& s : kShortcuts)
        if (s.key == key && s.mods == wanted) return s;
    return std::nullopt;
}

}  // namespace pv::input
