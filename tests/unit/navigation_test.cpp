// World navigation with the grips (interchange/navigation.h, controls.h): one grip drags the
// world, two scale it about their midpoint and turn it about the vertical; strokes afterwards land
// where the tip is in the world as it is shown. Expected values are worked out by hand from the
// poses in each test, not through the navigation functions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "polyvox/interchange/controls.h"

namespace pv::interchange {
namespace {

constexpr float kTipOffset = 0.06f;

struct Artist {
    ControlState state;
    ControlContext context;
    int64_t t = 0;
    std::vector<PaintSegment> segments;
    std::vector<TransformLayer> moves;

    Artist() {
        Layer l;
        l.id = LayerId{1};
        l.voxel_size = 0.01f;
        context.layer = l;
        context.brush.extent = glm::vec3(0.02f);
        context.settings.tip_offset = kTipOffset;
    }

    // Hands held level (identity orientation, so the tip is kTipOffset along -z of the aim).
    input::InputFrame frame(glm::vec3 left, glm::vec3 right, bool grip_left, bool grip_right,
                            float trigger = 0.0f) const {
        input::InputFrame f;
        f.focused = true;
        f.time_ns = t;
        input::HandInput& l = f.hand(input::Hand::kLeft);
        input::HandInput& r = f.hand(input::Hand::kRight);
        l.aim_valid = l.grip_valid = r.aim_valid = r.grip_valid = true;
        l.aim.position = l.grip.position = left;
        r.aim.position = r.grip.position = right;
        l.grip_click = grip_left;
        r.grip_click = grip_right;
        r.trigger = trigger;
        return f;
    }
    void feed(const input::InputFrame& f) {
        ControlStep s = step(state, f, context);
        state = s.state;
        t += 11'000'000;
        for (const Command& c : s.commands) {
            if (const auto* p = std::get_if<PaintSegment>(&c)) segments.push_back(*p);
            if (const auto* m = std::get_if<TransformLayer>(&c)) moves.push_back(*m);
        }
    }
    // Moves both hands from (l0, r0) to (l1, r1) in small steps (as hands move), both gripping.
    void two_hand_grab(glm::vec3 l0, glm::vec3 r0, glm::vec3 l1, glm::vec3 r1) {
        const int steps = 40;
        for (int i = 0; i <= steps; ++i) {
            const float k = float(i) / float(steps);
            feed(frame(glm::mix(l0, l1, k), glm::mix(r0, r1, k), true, true));
        }
        feed(frame(l1, r1, false, false));  // released
    }
    // A dab with the right hand whose aim pose is at `aim`: the tip is 6 cm ahead (-z).
    PaintSegment dab(glm::vec3 aim) {
        feed(frame({-1, 1, 0}, aim, false, false, 0.0f));
        feed(frame({-1, 1, 0}, aim, false, false, 1.0f));
        feed(frame({-1, 1, 0}, aim, false, false, 0.0f));
        EXPECT_FALSE(segments.empty());
        return segments.empty() ? PaintSegment{} : segments.front();
    }
};

void expect_near(glm::vec3 got, glm::vec3 want, float tolerance, const char* what) {
    EXPECT_NEAR(glm::length(got - want), 0.0f, tolerance)
        << what << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", "
        << want.y << ", " << want.z << ")";
}

TEST(Navigation, OneGripDragsTheWorldAndTheLayerStaysPutInIt) {
    Artist a;
    const glm::vec3 right(0.3f, 1.2f, -0.4f);
    // The left grip pulls 30 cm towards the artist (+z) in 1 cm steps.
    for (int i = 0; i <= 30; ++i)
        a.feed(a.frame({-0.3f, 1.0f, -0.5f + 0.01f * float(i)}, right, true, false));
    a.feed(a.frame({-0.3f, 1.0f, -0.2f}, right, false, false));
    EXPECT_TRUE(a.moves.empty()) << "grabbing the world never moves a layer within it";
    expect_near(a.state.navigation.position, {0.0f, 0.0f, 0.3f}, 1e-5f, "the world moved with the hand");
    EXPECT_FLOAT_EQ(a.state.navigation.scale, 1.0f);
    // A dab with the right hand: its tip is at (0.3, 1.2, -0.46) in the room, which is 30 cm
    // further (-z) in the world that moved 30 cm towards the artist.
    const PaintSegment d = a.dab(right);
    expect_near(d.p0, {0.3f, 1.2f, -0.46f - 0.3f}, 1e-5f, "the dab in the world");
}

TEST(Navigation, TwoGripsScaleTheWorldAboutTheirMidpointAndTheBrushPaintsSmaller) {
    Artist a;
    // Hands 20 cm apart about (0, 1, -0.5), drawn apart to 40 cm: the world shown twice as large.
    a.two_hand_grab({-0.1f, 1.0f, -0.5f}, {0.1f, 1.0f, -0.5f}, {-0.2f, 1.0f, -0.5f}, {0.2f, 1.0f, -0.5f});
    EXPECT_NEAR(a.state.navigation.scale, 2.0f, 1e-4f);
    EXPECT_TRUE(a.moves.empty());
    // The midpoint m = (0, 1, -0.5) stays: a room point P shows world point m + (P - m) / 2.
    // The tip of an aim at (0.1, 1.1, -0.44) is P = (0.1, 1.1, -0.5): world (0.05, 1.05, -0.5).
    const PaintSegment d = a.dab({0.1f, 1.1f, -0.44f});
    expect_near(d.p0, {0.05f, 1.05f, -0.5f}, 1e-4f, "the dab in the scaled world");
    // A 2 cm tip at the hand is 1 cm in a world shown twice its size.
    expect_near(d.brush.extent, glm::vec3(0.01f), 1e-6f, "the tip's extent in the world");
}

TEST(Navigation, TwoGripsTurnTheWorldAboutTheVerticalAndKeepItUpright) {
    Artist a;
    // The hands' line turns a quarter turn about the vertical through their midpoint (0, 1, -0.5)
    // (from along +x to along -z) while the right hand also rises 10 cm: the world turns 90° about
    // y (x -> -z) and does not roll; the rise only shortens nothing (the distance changes a little,
    // so the scale changes with it: sqrt(0.2^2 + 0.1^2) / 0.2).
    a.two_hand_grab({-0.1f, 1.0f, -0.5f}, {0.1f, 1.0f, -0.5f}, {0.0f, 0.95f, -0.4f}, {0.0f, 1.05f, -0.6f});
    const glm::quat q = a.state.navigation.orientation;
    expect_near(q * glm::vec3(0, 1, 0), {0, 1, 0}, 1e-4f, "up stays up");
    expect_near(q * glm::vec3(1, 0, 0), {0, 0, -1}, 1e-4f, "x turned onto -z");
    EXPECT_NEAR(a.state.navigation.scale, std::sqrt(0.2f * 0.2f + 0.1f * 0.1f) / 0.2f, 1e-4f);
    // The midpoint is still where it was: the world point there shows there.
    const glm::vec3 m(0.0f, 1.0f, -0.5f);
    const Navigation& n = a.state.navigation;
    expect_near(n.position + n.orientation * (n.scale * m), m, 1e-4f, "the midpoint's world point stays");
}

TEST(Navigation, FreeTurnAlsoRollsTheWorld) {
    Artist a;
    a.context.settings.free_turn = true;
    // The hands' line tilts from along +x to 45° up towards +y, the same length.
    const float c = 0.1f * std::sqrt(0.5f);
    a.two_hand_grab({-0.1f, 1.0f, -0.5f}, {0.1f, 1.0f, -0.5f}, {-c, 1.0f - c, -0.5f}, {c, 1.0f + c, -0.5f});
    expect_near(a.state.navigation.orientation * glm::vec3(1, 0, 0), {std::sqrt(0.5f), std::sqrt(0.5f), 0},
                1e-4f, "x follows the hands' line");
    EXPECT_NEAR(a.state.navigation.scale, 1.0f, 1e-4f);
}

TEST(Navigation, TheWorldsScaleStaysWithinAHundredfoldEitherWay) {
    Artist a;
    for (int i = 0; i < 6; ++i)  // each pull apart from 2 cm to 40 cm: 20x
        a.two_hand_grab({-0.01f, 1.0f, -0.5f}, {0.01f, 1.0f, -0.5f}, {-0.2f, 1.0f, -0.5f},
                        {0.2f, 1.0f, -0.5f});
    EXPECT_FLOAT_EQ(a.state.navigation.scale, 100.0f);
    for (int i = 0; i < 12; ++i)
        a.two_hand_grab({-0.2f, 1.0f, -0.5f}, {0.2f, 1.0f, -0.5f}, {-0.01f, 1.0f, -0.5f},
                        {0.01f, 1.0f, -0.5f});
    EXPECT_FLOAT_EQ(a.state.navigation.scale, 0.01f);
}

TEST(Navigation, GrabbingTheLayerInAScaledWorldMovesItInWorldUnits) {
    Artist a;
    a.two_hand_grab({-0.1f, 1.0f, -0.5f}, {0.1f, 1.0f, -0.5f}, {-0.2f, 1.0f, -0.5f}, {0.2f, 1.0f, -0.5f});
    ASSERT_NEAR(a.state.navigation.scale, 2.0f, 1e-4f);
    a.context.settings.grab = GrabTarget::kLayer;
    // The left grip moves 20 cm up in the room: 10 cm in the world shown twice its size.
    for (int i = 0; i <= 20; ++i)
        a.feed(a.frame({-0.3f, 1.0f + 0.01f * float(i), -0.5f}, {0.3f, 1, 0}, true, false));
    ASSERT_FALSE(a.moves.empty());
    expect_near(a.moves.back().position, {0.0f, 0.1f, 0.0f}, 1e-4f, "the layer's corner moved 10 cm up");
    EXPECT_NEAR(a.moves.back().voxel_size, 0.01f, 1e-7f) << "one hand does not scale the layer";
    EXPECT_NEAR(a.state.navigation.scale, 2.0f, 1e-4f) << "the world stays as it was";
}

TEST(Navigation, AStrokeWhileTheWorldIsDraggedStaysWhereItWasPainted) {
    Artist a;
    // The right trigger paints a dab at a still tip while the left grip drags the world 10 cm in
    // +x: the next segment starts where the dab was in the world and ends 10 cm further back in it.
    const glm::vec3 aim(0.3f, 1.2f, -0.4f);
    a.feed(a.frame({-0.3f, 1, -0.5f}, aim, false, false, 0.0f));
    a.feed(a.frame({-0.3f, 1, -0.5f}, aim, false, false, 1.0f));  // the dab
    for (int i = 0; i <= 10; ++i)
        a.feed(a.frame({-0.3f + 0.01f * float(i), 1, -0.5f}, aim, true, false, 1.0f));
    a.feed(a.frame({-0.2f, 1, -0.5f}, aim, false, false, 1.0f));
    a.feed(a.frame({-0.2f, 1, -0.5f}, aim, false, false, 0.0f));
    ASSERT_GE(a.segments.size(), 2u);
    expect_near(a.segments.front().p0, {0.3f, 1.2f, -0.46f}, 1e-5f, "the dab");
    expect_near(a.segments.back().p1, {0.2f, 1.2f, -0.46f}, 1e-4f, "the stroke's end in the moved world");
    for (size_t i = 1; i < a.segments.size(); ++i)
        expect_near(a.segments[i].p0, a.segments[i - 1].p1, 1e-5f, "the stroke is continuous in the world");
}

}  // namespace
}  // namespace pv::interchange
