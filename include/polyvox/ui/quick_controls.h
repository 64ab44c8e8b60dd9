// quick_controls.h — the controller shortcuts that work without opening the menu (docs/ui.md):
//
//   menu button (either hand)                    opens the menu, or closes it when open
//   painting hand's trackpad, click on the left  undo   } while the menu is closed; held, they
//   painting hand's trackpad, click on the right redo   } repeat like the menu's pad does
//
// Each undo or redo asks for a short haptic tick on the painting hand. Plain logic on HandInputs,
// so tests drive it without a headset.
#pragma once

#include "polyvox/input/input_frame.h"

namespace pv::ui {

struct QuickEvents {
    bool toggle_menu = false;
    int undo = 0;  // how many undos (or redos) this frame asks for: 0 or 1 (repeats come one a frame)
    int redo = 0;
    bool tick() const { return undo + redo > 0; }
};

class QuickControls {
public:
    static constexpr float kSideDeadZone = 0.3f;  // |x| below this is the pad's centre, not a side
    float repeat_delay_s = 0.45f;
    float repeat_interval_s = 0.15f;

    // `painting`: the painting hand; `other`: the other one. `menu_open`: the menu is showing a
    // page (then the pad belongs to the menu); `stroke_open`: a stroke is under way (then the
    // pad does nothing here).
    QuickEvents update(const input::HandInput& painting, const input::HandInput& other, bool menu_open,
                       bool stroke_open, float dt_s);

    // Whether the painting hand's pad is on a side this frame (then the menu's pad navigation
    // must not also see it: a touch on the right would open a page).
    static bool on_side(const input::HandInput& hand);

private:
    bool menu_down_[2] = {false, false};
    int held_side_ = 0;  // -1 left, +1 right, 0 none
    float held_s_ = 0.0f;
    float next_repeat_s_ = 0.0f;
};

}  // namespace pv::ui
