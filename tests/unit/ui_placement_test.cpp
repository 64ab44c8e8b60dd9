// The panel's pose for sequences of head poses under position lock and rotation lock, the move
// mode, and the laser's ray against the panel.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "polyvox/ui/placement.h"

namespace pv::ui {
namespace {

constexpr float kEps = 1e-4f;
const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

input::Pose head(glm::vec3 position, float yaw, float pitch = 0.0f) {
    return {position, glm::angleAxis(yaw, kUp) * glm::angleAxis(pitch, glm::vec3(1.0f, 0.0f, 0.0f))};
}

void expect_near(glm::vec3 a, glm::vec3 b, const char* what) {
    EXPECT_NEAR(a.x, b.x, kEps) << what;
    EXPECT_NEAR(a.y, b.y, kEps) << what;
    EXPECT_NEAR(a.z, b.z, kEps) << what;
}

// The panel's face (+z) points at the head.
void expect_faces(const PanelPose& p, glm::vec3 eye) {
    const glm::vec3 normal = p.orientation * glm::vec3(0.0f, 0.0f, 1.0f);
    EXPECT_GT(glm::dot(normal, glm::normalize(eye - p.centre)), 0.999f);
}

PanelSettings straight_ahead() {
    PanelSettings s;
    s.direction = {0.0f, 0.0f, -1.0f};
    s.distance = 0.5f;
    return s;
}

TEST(UiPlacement, YawOfForward) {
    EXPECT_NEAR(yaw_of(glm::quat(1, 0, 0, 0)), 0.0f, kEps);
    EXPECT_NEAR(yaw_of(glm::angleAxis(0.7f, kUp)), 0.7f, kEps);
    EXPECT_NEAR(yaw_of(head({}, -1.2f, 0.5f).orientation), -1.2f, kEps) << "pitch does not change the yaw";
}

TEST(UiPlacement, PositionLockKeepsTheOffsetButNotTheRotation) {
    Placement place(straight_ahead());
    const float quarter = glm::half_pi<float>();
    PanelPose p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f));
    expect_near(p.centre, {0.0f, 1.6f, -0.5f}, "placed ahead of the head");
    expect_faces(p, {0.0f, 1.6f, 0.0f});

    // Looking away (yaw and pitch) leaves the panel where it was.
    p = place.update(head({0.0f, 1.6f, 0.0f}, quarter, 0.4f));
    expect_near(p.centre, {0.0f, 1.6f, -0.5f}, "looking away");
    // Walking carries it along by the same offset.
    p = place.update(head({1.0f, 1.2f, 2.0f}, quarter));
    expect_near(p.centre, {1.0f, 1.2f, 1.5f}, "walking");
    expect_faces(p, {1.0f, 1.2f, 2.0f});
    EXPECT_NEAR(p.size.x, kPanelWidth, kEps);
    EXPECT_NEAR(p.size.y, kPanelWidth * 640.0f / 512.0f, kEps);
}

TEST(UiPlacement, PositionLockUsesTheYawWhenPlaced) {
    Placement place(straight_ahead());
    const float quarter = glm::half_pi<float>();
    // Placed while looking along -x (yaw +90 degrees) and down: the offset turns with the yaw only.
    PanelPose p = place.update(head({0.0f, 1.6f, 0.0f}, quarter, -0.5f));
    expect_near(p.centre, {-0.5f, 1.6f, 0.0f}, "ahead in the yaw frame, level");
    p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f));
    expect_near(p.centre, {-0.5f, 1.6f, 0.0f}, "stays after turning back");
}

TEST(UiPlacement, RotationLockFollowsTheHead) {
    PanelSettings s = straight_ahead();
    s.rotation_lock = true;
    Placement place(s);
    const float quarter = glm::half_pi<float>();
    PanelPose p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f));
    expect_near(p.centre, {0.0f, 1.6f, -0.5f}, "ahead");
    p = place.update(head({0.0f, 1.6f, 0.0f}, quarter));
    expect_near(p.centre, {-0.5f, 1.6f, 0.0f}, "turned with the head");
    expect_faces(p, {0.0f, 1.6f, 0.0f});
    const float up = 0.5f;
    p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f, up));
    expect_near(p.centre, {0.0f, 1.6f + 0.5f * std::sin(up), -0.5f * std::cos(up)},
                "tilted up with the head");
    expect_faces(p, {0.0f, 1.6f, 0.0f});
    // The panel's up is the head's up: it stays upright in view.
    const glm::vec3 panel_up = p.orientation * kUp, head_up = glm::angleAxis(up, glm::vec3(1, 0, 0)) * kUp;
    expect_near(panel_up, head_up, "rolls with the head");
}

TEST(UiPlacement, SwitchingToPositionLockKeepsThePanelWhereItIs) {
    PanelSettings s = straight_ahead();
    s.rotation_lock = true;
    Placement place(s);
    const float quarter = glm::half_pi<float>();
    place.update(head({0.0f, 1.6f, 0.0f}, quarter));
    s.rotation_lock = false;
    place.set_settings(s);
    PanelPose p = place.update(head({0.0f, 1.6f, 0.0f}, quarter));
    expect_near(p.centre, {-0.5f, 1.6f, 0.0f}, "the yaw at the switch is the new reference");
    p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f));
    expect_near(p.centre, {-0.5f, 1.6f, 0.0f}, "then position lock holds it");
}

TEST(UiPlacement, MoveModeSetsANewRelativePosition) {
    Placement place(straight_ahead());
    const input::Pose h = head({0.0f, 1.6f, 0.0f}, 0.0f);
    place.update(h);
    place.begin_move();
    EXPECT_TRUE(place.moving());
    // The hand holds the panel 0.1 m along its aim (-z): at (0.3, 1.4, -0.4).
    place.update_move({{0.3f, 1.4f, -0.3f}, glm::quat(1, 0, 0, 0)});
    PanelPose p = place.update(h);
    expect_near(p.centre, {0.3f, 1.4f, -0.4f}, "follows the hand while moving");
    place.end_move(h);
    EXPECT_FALSE(place.moving());
    const glm::vec3 offset(0.3f, -0.2f, -0.4f);
    EXPECT_NEAR(place.settings().distance, glm::length(offset), kEps);
    expect_near(place.settings().direction, glm::normalize(offset), "stored direction");
    // Position lock keeps the new offset as the head turns and walks.
    p = place.update(head({1.0f, 1.6f, 0.0f}, 2.0f));
    expect_near(p.centre, glm::vec3(1.0f, 1.6f, 0.0f) + offset, "the new offset holds");
}

TEST(UiPlacement, EndMoveClampsTheDistance) {
    Placement place(straight_ahead());
    const input::Pose h = head({0.0f, 1.6f, 0.0f}, 0.0f);
    place.update(h);
    place.begin_move();
    place.update_move({{0.0f, 1.6f, 4.9f}, glm::quat(1, 0, 0, 0)});  // 5 m behind
    place.end_move(h);
    EXPECT_NEAR(place.settings().distance, kMaxPanelDistance, kEps);
}

TEST(UiPlacement, RayHitsThePanelInPixels) {
    PanelPose p;
    p.centre = {0.0f, 1.5f, -1.0f};  // facing +z, 0.32 x 0.4 m
    std::optional<PanelHit> hit = intersect_panel(p, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f, -1.0f});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->pixel.x, 256.0f, 1e-2f);
    EXPECT_NEAR(hit->pixel.y, 320.0f, 1e-2f);
    EXPECT_NEAR(hit->distance, 1.0f, kEps);
    // Up and to the left of the centre is towards pixel (0, 0).
    hit = intersect_panel(p, {-0.15f, 1.69f, 0.0f}, {0.0f, 0.0f, -1.0f});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->pixel.x, 256.0f * (1.0f - 0.15f / 0.16f), 1e-2f);
    EXPECT_NEAR(hit->pixel.y, 320.0f * (1.0f - 0.19f / 0.2f), 1e-2f);
    EXPECT_FALSE(intersect_panel(p, {0.3f, 1.5f, 0.0f}, {0.0f, 0.0f, -1.0f})) << "beside the panel";
    EXPECT_FALSE(intersect_panel(p, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f, 1.0f})) << "pointing away";
    EXPECT_FALSE(intersect_panel(p, {0.0f, 1.5f, -2.0f}, {0.0f, 0.0f, 1.0f})) << "from behind";
}

TEST(UiPlacement, LaserPointerFromTheAimPose) {
    PanelPose p;
    p.centre = {0.0f, 1.5f, -1.0f};
    input::HandInput hand;
    hand.aim_valid = true;
    hand.aim = {{0.0f, 1.5f, 0.0f}, glm::quat(1, 0, 0, 0)};  // aim -z
    PointerInput ptr = laser_pointer(p, hand, true);
    EXPECT_TRUE(ptr.hovering);
    EXPECT_TRUE(ptr.down);
    EXPECT_NEAR(ptr.pixel.y, 320.0f, 1e-2f);
    hand.aim.orientation = glm::angleAxis(glm::half_pi<float>(), kUp);  // aims along -x: misses
    ptr = laser_pointer(p, hand, false);
    EXPECT_FALSE(ptr.hovering);
    hand.aim_valid = false;
    hand.aim.orientation = glm::quat(1, 0, 0, 0);
    EXPECT_FALSE(laser_pointer(p, hand, true).hovering) << "an untracked aim points nowhere";
}

TEST(UiPlacement, ScaleSizesThePanel) {
    PanelSettings s = straight_ahead();
    s.scale = 1.5f;
    Placement place(s);
    const PanelPose p = place.update(head({0.0f, 1.6f, 0.0f}, 0.0f));
    EXPECT_NEAR(p.size.x, 1.5f * kPanelWidth, kEps);
    const glm::vec4 corner = p.world_from_panel() * glm::vec4(0.5f, 0.5f, 0.0f, 1.0f);
    expect_near(glm::vec3(corner), p.centre + glm::vec3(p.size.x / 2, p.size.y / 2, 0.0f),
                "top-right corner");
}

}  // namespace
}  // namespace pv::ui
