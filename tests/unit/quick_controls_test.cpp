// QuickControls (ui/quick_controls.h): hand-made controller states, frame by frame, against the
// events an artist expects: one undo per click, repeats while held, the menu button once per press.
#include <gtest/gtest.h>

#include "polyvox/ui/quick_controls.h"

namespace pv::ui {
namespace {

input::HandInput pad(float x, float y, bool click) {
    input::HandInput h;
    h.trackpad = {x, y};
    h.trackpad_touch = true;
    h.trackpad_click = click;
    return h;
}

TEST(QuickControls, AClickOnTheLeftUndoesOnceAndOnTheRightRedoes) {
    QuickControls q;
    const input::HandInput none;
    EXPECT_EQ(q.update(pad(-0.8f, 0.1f, false), none, false, false, 0.011f).undo, 0)
        << "a touch alone does nothing";
    const QuickEvents press = q.update(pad(-0.8f, 0.1f, true), none, false, false, 0.011f);
    EXPECT_EQ(press.undo, 1);
    EXPECT_EQ(press.redo, 0);
    EXPECT_TRUE(press.tick());
    EXPECT_EQ(q.update(pad(-0.8f, 0.1f, true), none, false, false, 0.011f).undo, 0) << "held: no repeat yet";
    q.update(pad(0.0f, 0.0f, false), none, false, false, 0.011f);
    const QuickEvents right = q.update(pad(0.9f, -0.2f, true), none, false, false, 0.011f);
    EXPECT_EQ(right.redo, 1);
    EXPECT_EQ(right.undo, 0);
}

TEST(QuickControls, HoldingRepeatsAfterTheDelayAtTheInterval) {
    QuickControls q;
    const input::HandInput none;
    int undos = 0;
    // 1 s held at 100 frames a second: the press, then repeats at 0.45, 0.60, 0.75, 0.90 s.
    for (int f = 0; f < 100; ++f) undos += q.update(pad(-1.0f, 0.0f, true), none, false, false, 0.01f).undo;
    EXPECT_EQ(undos, 5);
}

TEST(QuickControls, TheCentreUpAndDownAndAnOpenMenuOrStrokeAreNotShortcuts) {
    const input::HandInput none;
    for (const auto& [x, y] : {std::pair{0.1f, 0.0f}, std::pair{0.2f, 0.9f}, std::pair{-0.3f, -0.8f}}) {
        QuickControls q;
        EXPECT_FALSE(q.update(pad(x, y, true), none, false, false, 0.01f).tick()) << x << "," << y;
    }
    QuickControls menu;
    EXPECT_FALSE(menu.update(pad(-0.9f, 0.0f, true), none, true, false, 0.01f).tick())
        << "the menu owns the pad";
    QuickControls stroke;
    EXPECT_FALSE(stroke.update(pad(-0.9f, 0.0f, true), none, false, true, 0.01f).tick()) << "mid-stroke";
    EXPECT_TRUE(QuickControls::on_side(pad(-0.9f, 0.0f, false)));
    EXPECT_FALSE(QuickControls::on_side(pad(-0.2f, 0.0f, true)));
}

TEST(QuickControls, TheMenuButtonTogglesOncePerPressOnEitherHand) {
    QuickControls q;
    input::HandInput up, down;
    down.menu_click = true;
    EXPECT_TRUE(q.update(down, up, false, false, 0.01f).toggle_menu);
    EXPECT_FALSE(q.update(down, up, true, false, 0.01f).toggle_menu) << "held";
    EXPECT_FALSE(q.update(up, up, true, false, 0.01f).toggle_menu);
    EXPECT_TRUE(q.update(up, down, true, false, 0.01f).toggle_menu) << "the other hand's button";
}

}  // namespace
}  // namespace pv::ui
