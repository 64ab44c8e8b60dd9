#include "polyvox/input/desktop_simulator.h"

#include <gtest/gtest.h>

#include "remote_packet.h"

namespace {

TEST(DesktopSimulator, ForwardMovesAlongMinusZAndTheHandsFollow) {
    pv::input::DesktopSimulator sim;
    const auto start = sim.update({}, 0.0);
    pv::input::DesktopControls c;
    c.forward = true;
    const auto moved = sim.update(c, 1.0);
    EXPECT_NEAR(moved.head.position.z - start.head.position.z, -pv::input::DesktopSimulator::kSpeed, 1e-5f);
    EXPECT_NEAR(moved.head.position.x, start.head.position.x, 1e-6f);
    const auto& r0 = start.hand(pv::input::Hand::kRight);
    const auto& r1 = moved.hand(pv::input::Hand::kRight);
    EXPECT_NEAR(r1.grip.position.z - r0.grip.position.z, -pv::input::DesktopSimulator::kSpeed, 1e-5f);
    EXPECT_LT(r0.grip.position.z, start.head.position.z);  // in front of the head
    EXPECT_EQ(moved.source, pv::input::InputSource::kDesktop);
    EXPECT_TRUE(moved.focused && moved.head_valid && r1.grip_valid && r1.aim_valid);
}

TEST(DesktopSimulator, RightDragTurnsTheHead) {
    pv::input::DesktopSimulator sim;
    pv::input::DesktopControls c;
    c.look = true;
    c.cursor_x = 100;
    sim.update(c, 0.01);
    c.cursor_x = 100 - 0.5 * 3.14159265 / pv::input::DesktopSimulator::kLookPerPixel;  // drag left 90 degrees
    const auto f = sim.update(c, 0.01);
    const glm::vec3 forward = f.head.orientation * glm::vec3(0, 0, -1);
    EXPECT_NEAR(forward.x, -1.0f, 1e-3f);  // now looking along -x
    // Moving the mouse without the button does not turn.
    c.look = false;
    c.cursor_x = 0;
    const auto g = sim.update(c, 0.01);
    EXPECT_NEAR((g.head.orientation * glm::vec3(0, 0, -1)).x, -1.0f, 1e-3f);
}

TEST(DesktopSimulator, ButtonsDriveTheRightController) {
    pv::input::DesktopSimulator sim;
    pv::input::DesktopControls c;
    c.trigger = true;
    c.pad_up = true;
    c.pad_right = true;
    c.grip = true;
    c.menu = true;
    const auto f = sim.update(c, 0.016);
    const auto& r = f.hand(pv::input::Hand::kRight);
    EXPECT_FLOAT_EQ(r.trigger, 1.0f);
    EXPECT_NEAR(r.trackpad.x, 0.7071068f, 1e-6f);
    EXPECT_NEAR(r.trackpad.y, 0.7071068f, 1e-6f);
    EXPECT_TRUE(r.trackpad_touch);
    EXPECT_FALSE(r.trackpad_click);
    EXPECT_TRUE(r.grip_click && r.menu_click);
    EXPECT_FLOAT_EQ(f.hand(pv::input::Hand::kLeft).trigger, 0.0f);
}

TEST(RemotePacket, CarriesTheScriptedStateInMonadosLayout) {
    pv::input::InputFrame f;
    f.head.position = {0.1f, 1.5f, -0.2f};
    auto& right = f.hand(pv::input::Hand::kRight);
    right.grip_valid = true;
    right.grip.position = {0.3f, 1.1f, -0.4f};
    right.trigger = 0.8f;
    right.trackpad = {0.7f, -0.4f};
    right.trackpad_click = true;
    right.menu_click = true;
    right.grip_click = true;
    pv::xr::remote::Packet base{};
    base.views[0].fov[0] = -0.8f;
    const auto p = pv::xr::remote::packet_for(f, base);
    const auto* bytes = reinterpret_cast<const uint8_t*>(&p);
    float v;
    std::memcpy(&v, bytes + 104 + 16 + 4, 4);  // centre pose: q (16 bytes), then p.y
    EXPECT_FLOAT_EQ(v, 1.5f);
    std::memcpy(&v, bytes + 136 + 120 + 72, 4);  // right controller trigger value
    EXPECT_FLOAT_EQ(v, 0.8f);
    EXPECT_FLOAT_EQ(p.right.trackpad[0], 0.7f);
    EXPECT_FLOAT_EQ(p.right.trackpad_force, 1.0f);
    EXPECT_FLOAT_EQ(p.right.squeeze_value, 1.0f);
    EXPECT_EQ(p.right.b_click, 1);
    EXPECT_EQ(p.right.active, 1);
    EXPECT_EQ(p.left.active, 0);
    EXPECT_FLOAT_EQ(p.views[0].fov[0], -0.8f);  // the service's field of view is kept
    EXPECT_EQ(std::memcmp(&p.header, "mndrmt3", 8), 0);
}

}  // namespace
