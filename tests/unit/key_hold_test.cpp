// KeyHold (input/key_hold.h): hand-timed press/release sequences against what a frame must see.
#include <gtest/gtest.h>

#include "polyvox/input/desktop_simulator.h"
#include "polyvox/input/key_hold.h"

namespace pv::input {
namespace {

constexpr int kW = 87;  // any key code

TEST(KeyHold, ATapBetweenTwoFramesIsSeenOnceAndForHowLongItWasDown) {
    KeyHold keys;
    keys.next_frame(1.0);
    keys.press(kW, 1.010);
    keys.release(kW, 1.030);  // both before the next frame reads the keys
    EXPECT_TRUE(keys.active(kW));
    EXPECT_FALSE(keys.down(kW));
    EXPECT_NEAR(keys.held_s(kW, 1.100), 0.020, 1e-9);
    keys.next_frame(1.100);
    EXPECT_FALSE(keys.active(kW));
    EXPECT_EQ(keys.held_s(kW, 1.200), 0.0);
}

TEST(KeyHold, AKeyHeldAcrossFramesCountsOnlyEachFramesShare) {
    KeyHold keys;
    keys.next_frame(0.0);
    keys.press(kW, 0.05);
    EXPECT_NEAR(keys.held_s(kW, 0.10), 0.05, 1e-9);
    keys.next_frame(0.10);
    EXPECT_NEAR(keys.held_s(kW, 0.30), 0.20, 1e-9);  // the whole of the second frame
    keys.next_frame(0.30);
    keys.release(kW, 0.35);
    EXPECT_NEAR(keys.held_s(kW, 0.40), 0.05, 1e-9);
    EXPECT_TRUE(keys.active(kW));  // down for part of this frame
}

TEST(KeyHold, RepeatsDoNotRestartAHold) {
    KeyHold keys;
    keys.next_frame(0.0);
    keys.press(kW, 0.01);
    keys.press(kW, 0.05);  // GLFW_REPEAT comes as another press
    EXPECT_NEAR(keys.held_s(kW, 0.10), 0.09, 1e-9);
}

TEST(KeyHold, TwoTapsInOneFrameAddUp) {
    KeyHold keys;
    keys.next_frame(0.0);
    keys.press(kW, 0.01);
    keys.release(kW, 0.02);
    keys.press(kW, 0.05);
    keys.release(kW, 0.08);
    EXPECT_NEAR(keys.held_s(kW, 0.10), 0.04, 1e-9);
}

TEST(KeyHold, AnUnknownKeyIsUpAndHeldForNothing) {
    KeyHold keys;
    keys.release(42, 1.0);  // a release without a press (the key was down before the window)
    EXPECT_FALSE(keys.active(42));
    EXPECT_EQ(keys.held_s(42, 2.0), 0.0);
}

TEST(DesktopSimulator, MovesByTheTimeAKeyWasHeldNotByTheFrame) {
    // A 40 ms tap inside a 500 ms frame moves 40 ms worth: 1.5 m/s x 0.04 s = 6 cm along -z.
    DesktopSimulator sim;
    const glm::vec3 start = sim.position();
    DesktopControls c;
    c.held_known = true;
    c.forward = true;
    c.forward_s = 0.04;
    sim.update(c, 0.5);
    EXPECT_NEAR(sim.position().z - start.z, -0.06f, 1e-5f);
    EXPECT_NEAR(sim.position().x, start.x, 1e-6f);
    // Forward and right held the whole frame go no faster than one key, diagonally.
    DesktopControls d;
    d.held_known = true;
    d.forward_s = d.right_s = 0.1;
    const glm::vec3 before = sim.position();
    sim.update(d, 0.1);
    EXPECT_NEAR(glm::length(sim.position() - before), 0.15f, 1e-5f);
}

}  // namespace
}  // namespace pv::input
