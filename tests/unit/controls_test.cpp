// The Interchange's pure control function: strokes from the trigger and the moving tip, split
// when fast, paused on tracking loss; grabs that move, turn and scale the selected layer.
#include <gtest/gtest.h>

#include "polyvox/interchange/controls.h"

namespace pv::interchange {
namespace {

struct Session {
    ControlState state;
    ControlContext context;
    int64_t t = 0;
    std::vector<PaintSegment> segments;
    std::vector<TransformLayer> moves;

    Session() {
        Layer l;
        l.id = LayerId{3};
        context.layer = l;
        context.brush.extent = glm::vec3(0.02f);
    }

    // One frame with the right hand's aim pose at `tip` (the tip offset is removed) and the trigger.
    input::InputFrame frame(glm::vec3 tip, float trigger, bool tracked = true) const {
        input::InputFrame f;
        f.focused = true;
        f.time_ns = t;
        input::HandInput& h = f.hand(input::Hand::kRight);
        h.aim_valid = h.grip_valid = tracked;
        h.aim.position = h.grip.position = tip + glm::vec3(0.0f, 0.0f, context.settings.tip_offset);
        h.trigger = trigger;
        return f;
    }
    ControlStep feed(const input::InputFrame& f) {
        ControlStep s = step(state, f, context);
        state = s.state;
        t += 11'000'000;  // 90 Hz
        for (const Command& c : s.commands) {
            if (const auto* p = std::get_if<PaintSegment>(&c)) segments.push_back(*p);
            if (const auto* m = std::get_if<TransformLayer>(&c)) moves.push_back(*m);
        }
        return s;
    }
};

TEST(Controls, PressHoldReleaseMakesABeginDabMiddleSegmentsAndAnEnd) {
    Session s;
    s.feed(s.frame({0, 1, 0}, 0.0f));
    EXPECT_TRUE(s.segments.empty());
    const ControlStep began = s.feed(s.frame({0, 1, 0}, 0.9f));
    EXPECT_TRUE(began.stroke_began);
    ASSERT_EQ(s.segments.size(), 1u);
    EXPECT_EQ(s.segments[0].phase, PV_PHASE_BEGIN);
    EXPECT_EQ(s.segments[0].p0, s.segments[0].p1);
    EXPECT_NEAR(s.segments[0].p0.y, 1.0f, 1e-6f);
    EXPECT_EQ(s.segments[0].layer, LayerId{3});
    s.feed(s.frame({0.005f, 1, 0}, 0.8f));
    s.feed(s.frame({0.010f, 1, 0}, 0.7f));
    ASSERT_EQ(s.segments.size(), 3u);
    EXPECT_EQ(s.segments[1].phase, PV_PHASE_MIDDLE);
    EXPECT_NEAR(s.segments[1].p0.x, 0.0f, 1e-6f);
    EXPECT_NEAR(s.segments[1].p1.x, 0.005f, 1e-6f);
    EXPECT_NEAR(s.segments[2].weight, 0.7f, 1e-6f);
    EXPECT_NEAR(s.segments[2].speed, 0.005f / 0.011f, 1e-3f);
    s.feed(s.frame({0.012f, 1, 0}, 0.1f));  // released
    ASSERT_EQ(s.segments.size(), 4u);
    EXPECT_EQ(s.segments[3].phase, PV_PHASE_END);
    s.feed(s.frame({0.02f, 1, 0}, 0.1f));
    EXPECT_EQ(s.segments.size(), 4u) << "nothing is painted after the release";
}

TEST(Controls, TheWeightFollowsTheBrushResponse) {
    // Hand-computed: weight 0.8 at half travel is 0.8 (constant), 0.4 (linear), 0.2 (soft: 0.8 * 0.25).
    const WeightResponse constant{WeightCurve::kConstant, 0.8f}, linear{WeightCurve::kLinear, 0.8f},
        soft{WeightCurve::kSoft, 0.8f};
    EXPECT_FLOAT_EQ(stroke_weight(constant, 0.5f), 0.8f);
    EXPECT_FLOAT_EQ(stroke_weight(linear, 0.5f), 0.4f);
    EXPECT_FLOAT_EQ(stroke_weight(soft, 0.5f), 0.2f);
    EXPECT_FLOAT_EQ(stroke_weight(soft, 2.0f), 0.8f) << "the trigger is clamped to 0..1";
    Session s;
    s.context.settings.weight = soft;
    s.feed(s.frame({0, 1, 0}, 0.9f));
    ASSERT_EQ(s.segments.size(), 1u);
    EXPECT_NEAR(s.segments[0].weight, 0.8f * 0.81f, 1e-6f);
}

TEST(Controls, TheMenuHoldsTheTriggerWhileThePointerIsOnThePanelOrThePanelMoves) {
    for (const MenuFocus focus : {MenuFocus{true, false}, MenuFocus{false, true}}) {
        Session s;
        s.context.menu = focus;
        s.feed(s.frame({0, 1, 0}, 0.9f));
        s.feed(s.frame({0.004f, 1, 0}, 0.9f));
        EXPECT_TRUE(s.segments.empty()) << "the trigger clicks the menu instead of painting";
        s.context.menu = {};
        s.feed(s.frame({0.008f, 1, 0}, 0.9f));
        ASSERT_EQ(s.segments.size(), 1u) << "off the panel, a held trigger begins a stroke";
        EXPECT_EQ(s.segments[0].phase, PV_PHASE_BEGIN);
        s.context.menu = focus;
        s.feed(s.frame({0.012f, 1, 0}, 0.9f));
        ASSERT_EQ(s.segments.size(), 2u);
        EXPECT_EQ(s.segments[1].phase, PV_PHASE_END) << "back on the panel, the stroke ends as if released";
    }
}

TEST(Controls, TheTriggerHasHysteresis) {
    Session s;
    s.feed(s.frame({0, 1, 0}, 0.5f));
    EXPECT_TRUE(s.segments.empty()) << "0.5 is below the press threshold";
    s.feed(s.frame({0, 1, 0}, 0.6f));
    s.feed(s.frame({0.004f, 1, 0}, 0.4f));  // above the release threshold: still painting
    EXPECT_EQ(s.segments.size(), 2u);
}

TEST(Controls, FastMotionIsSplitIntoPiecesNoLongerThanHalfTheTip) {
    Session s;
    s.feed(s.frame({0, 1, 0}, 1.0f));
    s.feed(s.frame({0.1f, 1, 0}, 1.0f));  // 10 cm in one frame with a 2 cm tip
    ASSERT_EQ(s.segments.size(), 1u + 10u);
    for (size_t i = 1; i < s.segments.size(); ++i) {
        EXPECT_LE(glm::length(s.segments[i].p1 - s.segments[i].p0), 0.01f + 1e-6f);
        EXPECT_NEAR(s.segments[i].p0.x, s.segments[i - 1].p1.x, 1e-6f) << "the pieces join up";
    }
    EXPECT_NEAR(s.segments.back().p1.x, 0.1f, 1e-6f);
}

TEST(Controls, LosingTrackingPausesTheStrokeWithoutASegmentAcrossTheGap) {
    Session s;
    s.feed(s.frame({0, 1, 0}, 1.0f));
    s.feed(s.frame({0.005f, 1, 0}, 1.0f));
    const size_t before = s.segments.size();
    s.feed(s.frame({0.5f, 0.2f, 0.3f}, 1.0f, false));  // garbage pose, flagged invalid
    s.feed(s.frame({0.3f, 1, 0}, 1.0f, false));
    EXPECT_EQ(s.segments.size(), before);
    s.feed(s.frame({0.2f, 1, 0}, 1.0f));  // tracked again: resume from here
    s.feed(s.frame({0.205f, 1, 0}, 1.0f));
    ASSERT_EQ(s.segments.size(), before + 1);
    EXPECT_NEAR(s.segments.back().p0.x, 0.2f, 1e-6f);
    for (const PaintSegment& seg : s.segments) EXPECT_LT(glm::length(seg.p1 - seg.p0), 0.011f);
}

TEST(Controls, NothingIsPaintedWithoutFocusOrWithoutALayer) {
    Session s;
    input::InputFrame f = s.frame({0, 1, 0}, 1.0f);
    f.focused = false;
    s.feed(f);
    s.feed(f);
    EXPECT_TRUE(s.segments.empty());
    Session none;
    none.context.layer.reset();
    none.feed(none.frame({0, 1, 0}, 1.0f));
    none.feed(none.frame({0.01f, 1, 0}, 1.0f));
    EXPECT_TRUE(none.segments.empty());
}

TEST(Controls, OneGripMovesTheLayerRigidlyWithTheHand) {
    Session s;
    input::InputFrame f = s.frame({0, 1, 0}, 0.0f);
    input::HandInput& left = f.hand(input::Hand::kLeft);
    left.grip_valid = true;
    left.grip_click = true;
    left.grip.position = {1, 1, 0};
    s.feed(f);  // the grab starts: no move yet
    EXPECT_TRUE(s.moves.empty());
    left.grip.position = {1, 1.5f, 0};
    left.grip.orientation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    s.feed(f);
    ASSERT_EQ(s.moves.size(), 1u);
    // The layer's corner was at the origin, (-1, -1, 0) from the hand; turned 90 degrees about y
    // and carried up half a metre.
    const glm::vec3 expected = glm::vec3(1, 1.5f, 0) + left.grip.orientation * glm::vec3(-1, -1, 0);
    EXPECT_NEAR(glm::length(s.moves[0].position - expected), 0.0f, 1e-5f);
    EXPECT_NEAR(std::abs(glm::dot(s.moves[0].orientation, left.grip.orientation)), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(s.moves[0].voxel_size, s.context.layer->voxel_size);
}

TEST(Controls, TwoGripsScaleAndTurnAboutTheMidpoint) {
    Session s;
    input::InputFrame f = s.frame({0, 1, 0}, 0.0f);
    for (input::Hand h : {input::Hand::kLeft, input::Hand::kRight}) {
        f.hand(h).grip_valid = true;
        f.hand(h).grip_click = true;
    }
    f.hand(input::Hand::kLeft).grip.position = {-0.5f, 1, 0};
    f.hand(input::Hand::kRight).grip.position = {0.5f, 1, 0};
    s.context.layer->position = {0, 1, 0};  // the corner at the midpoint
    s.feed(f);
    f.hand(input::Hand::kLeft).grip.position = {-1, 1, 0};
    f.hand(input::Hand::kRight).grip.position = {1, 1, 0};  // twice as far apart
    s.feed(f);
    ASSERT_EQ(s.moves.size(), 1u);
    EXPECT_NEAR(s.moves[0].voxel_size, 2.0f * s.context.layer->voxel_size, 1e-7f);
    EXPECT_NEAR(glm::length(s.moves[0].position - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
}

TEST(Controls, SplitKeepsPhasesAtTheEnds) {
    PaintSegment s;
    s.p0 = {0, 0, 0};
    s.p1 = {1, 0, 0};
    s.phase = PV_PHASE_END;
    const auto pieces = split_segment(s, glm::quat(1, 0, 0, 0), 0.25f);
    ASSERT_EQ(pieces.size(), 4u);
    EXPECT_EQ(pieces.front().phase, PV_PHASE_MIDDLE);
    EXPECT_EQ(pieces.back().phase, PV_PHASE_END);
}

}  // namespace
}  // namespace pv::interchange
