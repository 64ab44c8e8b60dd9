// The Interchange's pure control function: strokes from the trigger and the moving tip, split
// when fast, paused on tracking loss; grabs that move, turn and scale the selected layer (with
// GrabTarget::kLayer; the world's grabs are navigation_test.cpp's).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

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

TEST(Controls, TheOtherTriggerHeldAtThePressMakesAStraightLineFromPressToRelease) {
    Session s;
    auto with_other = [&](glm::vec3 tip, float trigger, float other) {
        input::InputFrame f = s.frame(tip, trigger);
        f.hand(input::Hand::kLeft).trigger = other;  // untracked: only its trigger is read
        return f;
    };
    s.feed(with_other({0, 1, 0}, 0.0f, 1.0f));
    s.feed(with_other({0, 1, 0}, 0.9f, 1.0f));
    ASSERT_EQ(s.segments.size(), 1u) << "the dab at the press";
    EXPECT_EQ(s.segments[0].phase, PV_PHASE_BEGIN);
    // A wavy path in between paints nothing; letting go of the other trigger changes nothing.
    for (int i = 1; i <= 20; ++i)
        s.feed(with_other({0.01f * float(i), 1.0f + 0.02f * std::sin(float(i)), 0.0f}, 0.9f,
                          i < 10 ? 1.0f : 0.0f));
    EXPECT_EQ(s.segments.size(), 1u);
    s.feed(with_other({0.3f, 1.1f, 0.0f}, 0.0f, 0.0f));
    ASSERT_GT(s.segments.size(), 1u);
    // The pieces run from the press to the release along one line, end to end, the last one END.
    const glm::vec3 a(0, 1, 0), b(0.3f, 1.1f, 0.0f);
    EXPECT_EQ(s.segments[1].p0, a);
    EXPECT_EQ(s.segments.back().p1, b);
    EXPECT_EQ(s.segments.back().phase, PV_PHASE_END);
    EXPECT_LE(s.segments.size() - 1, size_t(kMaxLinePieces));
    for (size_t i = 1; i < s.segments.size(); ++i) {
        const PaintSegment& p = s.segments[i];
        if (i > 1) {
            EXPECT_EQ(p.p0, s.segments[i - 1].p1);
        }
        for (const glm::vec3 q : {p.p0, p.p1})
            EXPECT_LT(glm::length(glm::cross(q - a, glm::normalize(b - a))), 1e-5f) << "off the line";
        // Half the tip, or a 16th of the line when that is longer (0.316 m / 16 = 19.8 mm here).
        EXPECT_LE(glm::length(p.p1 - p.p0), std::max(0.5f * 0.02f, glm::length(b - a) / 16.0f) + 1e-6f);
        EXPECT_EQ(p.orientation, s.segments[0].orientation) << "the press's orientation throughout";
    }
    // The next stroke, without the other trigger, is an ordinary one again.
    s.segments.clear();
    s.feed(with_other({0, 1, 0}, 0.9f, 0.0f));
    s.feed(with_other({0.005f, 1, 0}, 0.9f, 0.0f));
    ASSERT_EQ(s.segments.size(), 2u);
    EXPECT_EQ(s.segments[1].phase, PV_PHASE_MIDDLE);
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
    s.context.settings.grab = GrabTarget::kLayer;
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
    s.context.settings.grab = GrabTarget::kLayer;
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

// --- Bad input from the runtime or the hand (issue 14).

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::quat q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

TEST(Controls, AJumpEndsTheStrokeAndBeginsANewOneAtTheNewPose) {
    for (const float jump : {20.0f, 200.0f, 10'000.0f}) {
        Session s;
        s.feed(s.frame({0, 1, 0}, 1.0f));
        s.feed(s.frame({0.005f, 1, 0}, 1.0f));
        ASSERT_EQ(s.segments.size(), 2u);
        const glm::vec3 far(jump, 1, 0);
        const ControlStep jumped = s.feed(s.frame(far, 1.0f));
        EXPECT_EQ(jumped.commands.size(), 1u) << jump << " m: no column of pieces towards the jump";
        ASSERT_EQ(s.segments.size(), 3u) << jump << " m";
        EXPECT_EQ(s.segments[2].phase, PV_PHASE_BEGIN) << "a new stroke, with a dab at the new pose";
        EXPECT_NEAR(glm::length(s.segments[2].p0 - far), 0.0f, 1e-3f);
        EXPECT_EQ(s.segments[2].p0, s.segments[2].p1);
        s.feed(s.frame(far + glm::vec3(0.005f, 0, 0), 1.0f));  // and it goes on from there
        ASSERT_EQ(s.segments.size(), 4u);
        EXPECT_EQ(s.segments[3].phase, PV_PHASE_MIDDLE);
        for (const PaintSegment& seg : s.segments) EXPECT_LT(glm::length(seg.p1 - seg.p0), 0.011f);
    }
}

TEST(Controls, HugeOrInfiniteJumpsNeitherFreezeNorOverflow) {
    const float inf = std::numeric_limits<float>::infinity();
    for (const float jump : {10'000.0f, 1e19f, 3e38f, inf}) {
        Session s;
        s.feed(s.frame({0, 1, 0}, 1.0f));
        const ControlStep jumped = s.feed(s.frame({jump, 1, 0}, 1.0f));
        EXPECT_LE(jumped.commands.size(), 1u) << jump;
        const ControlStep back = s.feed(s.frame({0.01f, 1, 0}, 1.0f));
        EXPECT_LE(back.commands.size(), 1u) << jump;
        const ControlStep released = s.feed(s.frame({jump, 1, 0}, 0.0f));
        EXPECT_LE(released.commands.size(), 1u) << jump << ": the release does not paint the jump either";
        for (const PaintSegment& seg : s.segments) {
            EXPECT_TRUE(finite(seg.p0) && finite(seg.p1) && finite(seg.orientation)) << jump;
            EXPECT_LT(glm::length(seg.p1 - seg.p0), 0.011f) << jump;
        }
    }
}

TEST(Controls, HandSpeedsAreAllowedUpTo20MetresASecondAndHalfAMetreAFrame) {
    // 15 m/s at 90 Hz (16.5 cm a frame) is a fast gesture: it paints on, split.
    Session fast;
    fast.feed(fast.frame({0, 1, 0}, 1.0f));
    fast.feed(fast.frame({0.165f, 1, 0}, 1.0f));
    ASSERT_EQ(fast.segments.size(), 1u + 17u);
    EXPECT_EQ(fast.segments[1].phase, PV_PHASE_MIDDLE);
    // 25 cm in 11 ms is 23 m/s: faster than a hand.
    Session faster;
    faster.feed(faster.frame({0, 1, 0}, 1.0f));
    faster.feed(faster.frame({0.25f, 1, 0}, 1.0f));
    ASSERT_EQ(faster.segments.size(), 2u);
    EXPECT_EQ(faster.segments[1].phase, PV_PHASE_BEGIN);
    // A long frame (a hitch of 100 ms) excuses 39.5 cm (4 m/s), but not 60 cm even after a second.
    Session hitch;
    hitch.feed(hitch.frame({0, 1, 0}, 1.0f));
    hitch.t += 89'000'000;
    hitch.feed(hitch.frame({0.395f, 1, 0}, 1.0f));
    ASSERT_EQ(hitch.segments.size(), 1u + 40u);
    EXPECT_EQ(hitch.segments.back().phase, PV_PHASE_MIDDLE);
    hitch.t += 1'000'000'000;
    hitch.feed(hitch.frame({1.0f, 1, 0}, 1.0f));
    ASSERT_EQ(hitch.segments.size(), 1u + 40u + 1u);
    EXPECT_EQ(hitch.segments.back().phase, PV_PHASE_BEGIN);
}

TEST(Controls, AClockThatStandsStillOrGoesBackStillCapsTheStep) {
    for (const int64_t back : {int64_t{11'000'000}, int64_t{1'000'000'000}}) {
        Session s;
        s.feed(s.frame({0, 1, 0}, 1.0f));
        s.t -= back;  // the same time stamp again, or one from before
        s.feed(s.frame({0.005f, 1, 0}, 1.0f));
        ASSERT_EQ(s.segments.size(), 2u) << "a small move still paints";
        EXPECT_EQ(s.segments[1].phase, PV_PHASE_MIDDLE);
        EXPECT_EQ(s.segments[1].speed, 0.0f) << "no speed without elapsed time";
        s.t -= back;
        s.feed(s.frame({0.605f, 1, 0}, 1.0f));
        ASSERT_EQ(s.segments.size(), 3u) << "60 cm in one frame is a jump";
        EXPECT_EQ(s.segments[2].phase, PV_PHASE_BEGIN);
    }
}

TEST(Controls, SplitIsBoundedTo256PiecesAndRefusesMore) {
    PaintSegment s;
    s.p0 = {0, 0, 0};
    s.p1 = {64.0f, 0, 0};
    EXPECT_EQ(split_segment(s, glm::quat(1, 0, 0, 0), 0.25f).size(), 256u);
    s.p1 = {64.1f, 0, 0};
    EXPECT_TRUE(split_segment(s, glm::quat(1, 0, 0, 0), 0.25f).empty()) << "257 pieces: refused";
    for (const float far : {10'000.0f, 1e19f, std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN()}) {
        s.p1 = {far, 0, 0};
        EXPECT_TRUE(split_segment(s, glm::quat(1, 0, 0, 0), 0.25f).empty()) << far;
    }
}

TEST(Controls, ASegmentTooLongForAThinTipBeginsANewStroke) {
    Session s;
    s.context.brush.extent = glm::vec3(0.001f);  // half a millimetre a piece: 20 cm is 400 pieces
    s.feed(s.frame({0, 1, 0}, 1.0f));
    const ControlStep step = s.feed(s.frame({0.2f, 1, 0}, 1.0f));
    ASSERT_EQ(step.commands.size(), 1u);
    EXPECT_EQ(s.segments.back().phase, PV_PHASE_BEGIN);
    EXPECT_NEAR(s.segments.back().p0.x, 0.2f, 1e-6f);
}

// The right hand's aim or grip pose, spoilt in one way.
enum class Spoil { kAimOrientation, kGripOrientation, kAimPosition, kGripPosition };
void spoil(input::HandInput& h, Spoil how, glm::quat q, glm::vec3 p) {
    switch (how) {
        case Spoil::kAimOrientation:
            h.aim.orientation = q;
            break;
        case Spoil::kGripOrientation:
            h.grip.orientation = q;
            break;
        case Spoil::kAimPosition:
            h.aim.position = p;
            break;
        case Spoil::kGripPosition:
            h.grip.position = p;
            break;
    }
}

TEST(Controls, ABadQuaternionOrPositionPausesTheStrokeLikeTrackingLoss) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const glm::quat bad_quats[] = {{nan, 0, 0, 0}, {1, inf, 0, 0},   {0, 0, 0, 0},
                                   {2, 0, 0, 0},   {0.85f, 0, 0, 0}, {1.12f, 0, 0, 0}};
    const glm::vec3 bad_positions[] = {{nan, 1, 0}, {0, inf, 0}, {0, 1, -inf}};
    const auto check = [&](Spoil how, glm::quat q, glm::vec3 p, const std::string& what) {
        Session s;
        s.feed(s.frame({0, 1, 0}, 1.0f));
        s.feed(s.frame({0.005f, 1, 0}, 1.0f));
        ASSERT_EQ(s.segments.size(), 2u) << what;
        input::InputFrame f = s.frame({0.01f, 1, 0}, 1.0f);
        spoil(f.hand(input::Hand::kRight), how, q, p);
        const ControlStep bad = s.feed(f);
        EXPECT_TRUE(bad.commands.empty()) << what << ": the pose is refused";
        s.feed(s.frame({0.1f, 1, 0}, 1.0f));  // good again, far away: resumes, no segment across the gap
        EXPECT_EQ(s.segments.size(), 2u) << what;
        s.feed(s.frame({0.105f, 1, 0}, 1.0f));
        ASSERT_EQ(s.segments.size(), 3u) << what;
        EXPECT_NEAR(s.segments[2].p0.x, 0.1f, 1e-6f) << what;
        for (const PaintSegment& seg : s.segments) {
            EXPECT_TRUE(finite(seg.p0) && finite(seg.p1) && finite(seg.orientation)) << what;
            EXPECT_NEAR(glm::length(seg.orientation), 1.0f, 1e-4f) << what;
        }
    };
    int n = 0;
    for (const Spoil how : {Spoil::kAimOrientation, Spoil::kGripOrientation}) {
        for (const glm::quat& q : bad_quats) check(how, q, {}, "quaternion case " + std::to_string(n++));
    }
    for (const Spoil how : {Spoil::kAimPosition, Spoil::kGripPosition}) {
        for (const glm::vec3& p : bad_positions) check(how, {}, p, "position case " + std::to_string(n++));
    }
}

TEST(Controls, AQuaternionNearUnitLengthIsNormalisedAndPaints) {
    Session s;
    input::InputFrame f = s.frame({0, 1, 0}, 1.0f);
    input::HandInput& h = f.hand(input::Hand::kRight);
    h.aim.orientation = 1.05f * glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    s.feed(f);
    ASSERT_EQ(s.segments.size(), 1u);
    EXPECT_NEAR(glm::length(s.segments[0].orientation), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(s.segments[0].p0 - h.aim.position), s.context.settings.tip_offset, 1e-6f)
        << "the tip offset is not stretched by |q|^2";
}

TEST(Controls, ReleasingAfterAGapPaintsNothingAcrossIt) {
    Session s;
    s.feed(s.frame({0, 1, 0}, 1.0f));
    s.feed(s.frame({0.005f, 1, 0}, 1.0f));
    s.feed(s.frame({0.2f, 1, 0}, 1.0f, false));
    s.feed(s.frame({0.1f, 1, 0}, 0.0f));  // tracked again as the trigger is released
    EXPECT_EQ(s.segments.size(), 2u);
}

// A frame with the left hand gripping at `left` (and the right at `right`, when given).
input::InputFrame grab_frame(const Session& s, glm::vec3 left, std::optional<glm::vec3> right = std::nullopt,
                             glm::quat left_q = {1, 0, 0, 0}) {
    input::InputFrame f = s.frame({0, 1, 0}, 0.0f);
    input::HandInput& l = f.hand(input::Hand::kLeft);
    l.grip_valid = l.aim_valid = l.grip_click = true;
    l.grip.position = l.aim.position = left;
    l.grip.orientation = l.aim.orientation = left_q;
    if (right) {
        input::HandInput& r = f.hand(input::Hand::kRight);
        r.grip_click = true;
        r.grip.position = r.aim.position = *right;
    }
    return f;
}

void expect_sane(const Session& s, const std::string& what) {
    const Navigation& n = s.state.navigation;
    EXPECT_TRUE(finite(n.position) && finite(n.orientation)) << what;
    EXPECT_LT(glm::length(n.position), 5.0f) << what << ": the world stays near the hands";
    EXPECT_NEAR(glm::length(n.orientation), 1.0f, 1e-4f) << what;
    EXPECT_TRUE(n.scale >= kMinWorldScale && n.scale <= 10.0f) << what;
    for (const TransformLayer& m : s.moves) {
        EXPECT_TRUE(finite(m.position) && finite(m.orientation)) << what;
        EXPECT_LT(glm::length(m.position), 5.0f) << what << ": the layer stays near the hands";
        EXPECT_TRUE(std::isfinite(m.voxel_size) && m.voxel_size > 0.0f) << what;
        EXPECT_LE(m.voxel_size, 10.0f * s.context.layer->voxel_size) << what;
    }
}

TEST(Controls, AGrabIgnoresJumpsAndBadPoses) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const GrabTarget target : {GrabTarget::kWorld, GrabTarget::kLayer})
        for (const float jump : {20.0f, 10'000.0f, 1e19f, inf, nan}) {
            Session one;
            one.context.settings.grab = target;
            one.feed(grab_frame(one, {1, 1, 0}));
            one.feed(grab_frame(one, {1, 1.01f, 0}));
            one.feed(grab_frame(one, {jump, 1, 0}));
            one.feed(grab_frame(one, {1, 1.02f, 0}));
            one.feed(grab_frame(one, {1, 1.03f, 0}));
            expect_sane(one, "one hand, jump " + std::to_string(jump));
            Session two;
            two.context.settings.grab = target;
            two.feed(grab_frame(two, {-0.5f, 1, 0}, glm::vec3(0.5f, 1, 0)));
            two.feed(grab_frame(two, {-0.5f, 1, 0}, glm::vec3(jump, 1, 0)));
            two.feed(grab_frame(two, {-0.5f, 1, 0}, glm::vec3(0.5f, 1, 0)));
            expect_sane(two, "two hands, jump " + std::to_string(jump));
        }
    const glm::quat bad_quats[] = {{nan, 0, 0, 0}, {1, inf, 0, 0}, {0, 0, 0, 0}, {3, 0, 0, 0}};
    for (const GrabTarget target : {GrabTarget::kWorld, GrabTarget::kLayer})
        for (const glm::quat& q : bad_quats) {
            Session s;
            s.context.settings.grab = target;
            s.feed(grab_frame(s, {1, 1, 0}));
            s.feed(grab_frame(s, {1, 1, 0}, std::nullopt, q));
            s.feed(grab_frame(s, {1, 1.01f, 0}));
            expect_sane(s, "a bad quaternion");
            for (const TransformLayer& m : s.moves) EXPECT_NEAR(glm::length(m.orientation), 1.0f, 1e-4f);
        }
}

TEST(Controls, TwoGripsAtOnePointNeitherDivideByZeroNorBlowUpTheScale) {
    for (const GrabTarget target : {GrabTarget::kWorld, GrabTarget::kLayer})
        for (const float apart : {0.0f, 2e-4f, 0.005f}) {
            Session s;
            s.context.settings.grab = target;
            s.feed(grab_frame(s, {0, 1, 0}, glm::vec3(apart, 1, 0)));
            s.feed(grab_frame(s, {-0.05f, 1, 0}, glm::vec3(0.05f + apart, 1, 0)));
            s.feed(grab_frame(s, {0, 1.01f, 0}, glm::vec3(0, 1.01f, 0)));
            if (target == GrabTarget::kLayer) {
                ASSERT_FALSE(s.moves.empty());
            } else {
                EXPECT_TRUE(s.moves.empty()) << "a world grab never moves the layer";
                EXPECT_GT(glm::length(s.state.navigation.position), 0.001f) << "the world followed the hands";
            }
            expect_sane(s, "hands " + std::to_string(apart) + " m apart");
        }
}

}  // namespace
}  // namespace pv::interchange
