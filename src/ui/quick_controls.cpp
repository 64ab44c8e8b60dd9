#include "polyvox/ui/quick_controls.h"

#include <cmath>

namespace pv::ui {

bool QuickControls::on_side(const input::HandInput& hand) {
    return (hand.trackpad_touch || hand.trackpad_click) && std::abs(hand.trackpad.x) >= kSideDeadZone &&
           std::abs(hand.trackpad.x) >= std::abs(hand.trackpad.y);
}

QuickEvents QuickControls::update(const input::HandInput& painting, const input::HandInput& other,
                                  bool menu_open, bool stroke_open, float dt_s) {
    QuickEvents out;
    // The menu button: on its press, once.
    const input::HandInput* hands[2] = {&painting, &other};
    for (int h = 0; h < 2; ++h) {
        const bool down = hands[h]->menu_click;
        if (down && !menu_down_[h]) out.toggle_menu = true;
        menu_down_[h] = down;
    }
    // Undo and redo: a click on a side of the painting hand's pad while nothing else owns it.
    const int side = !menu_open && !stroke_open && painting.trackpad_click && on_side(painting)
                         ? (painting.trackpad.x < 0.0f ? -1 : 1)
                         : 0;
    bool fire = false;
    if (side != held_side_) {
        held_side_ = side;
        held_s_ = 0.0f;
        next_repeat_s_ = repeat_delay_s;
        fire = side != 0;
    } else if (side != 0) {
        held_s_ += dt_s;
        if (held_s_ >= next_repeat_s_) {
            fire = true;
            next_repeat_s_ += repeat_interval_s;
        }
    }
    if (fire) (side < 0 ? out.undo : out.redo) = 1;
    return out;
}

}  // namespace pv::ui
