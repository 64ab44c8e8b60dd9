#include "polyvox/input/input_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using pv::input::PadDirection;
using pv::input::StrokeEvent;

TEST(TriggerButton, PressesAtThePressThresholdAndReleasesOnlyBelowRelease) {
    pv::input::TriggerButton t;  // 0.55 / 0.35
    EXPECT_FALSE(t.update(0.0f));
    EXPECT_FALSE(t.update(0.54f));
    EXPECT_TRUE(t.update(0.55f));
    // Between the thresholds it keeps its state: no chatter around either.
    EXPECT_TRUE(t.update(0.40f));
    EXPECT_TRUE(t.update(0.35f));
    EXPECT_FALSE(t.update(0.34f));
    EXPECT_FALSE(t.update(0.50f));
    EXPECT_TRUE(t.update(0.9f));
}

TEST(TriggerButton, NoisyValueAroundPressDoesNotChatter) {
    pv::input::TriggerButton t;
    int changes = 0;
    bool last = false;
    for (int i = 0; i < 100; ++i) {
        const float v = 0.55f + 0.1f * std::sin(float(i));  // 0.45 .. 0.65
        const bool now = t.update(v);
        changes += now != last;
        last = now;
    }
    EXPECT_EQ(changes, 1);  // pressed once, never released (never below 0.35)
}

TEST(TriggerButton, CustomThresholds) {
    pv::input::TriggerButton t({.press = 0.8f, .release = 0.2f});
    EXPECT_FALSE(t.update(0.7f));
    EXPECT_TRUE(t.update(0.8f));
    EXPECT_TRUE(t.update(0.25f));
    EXPECT_FALSE(t.update(0.1f));
}

TEST(PadDirection, MapsTheFourAxesCentreAndUntouched) {
    EXPECT_EQ(pv::input::pad_direction({0.0f, 0.9f}, true), pv::input::PadDirection::kUp);
    EXPECT_EQ(pv::input::pad_direction({0.0f, -0.9f}, true), pv::input::PadDirection::kDown);
    EXPECT_EQ(pv::input::pad_direction({-0.9f, 0.1f}, true), pv::input::PadDirection::kLeft);
    EXPECT_EQ(pv::input::pad_direction({0.9f, -0.2f}, true), pv::input::PadDirection::kRight);
    EXPECT_EQ(pv::input::pad_direction({0.1f, 0.1f}, true), pv::input::PadDirection::kCentre);
    EXPECT_EQ(pv::input::pad_direction({0.9f, 0.0f}, false), pv::input::PadDirection::kNone);
    // Diagonals go to the larger component; exact ties to up/down.
    EXPECT_EQ(pv::input::pad_direction({0.6f, 0.5f}, true), pv::input::PadDirection::kRight);
    EXPECT_EQ(pv::input::pad_direction({0.5f, 0.5f}, true), pv::input::PadDirection::kUp);
    EXPECT_EQ(pv::input::pad_direction({0.5f, 0.0f}, true, 0.6f), pv::input::PadDirection::kCentre);
    EXPECT_EQ(pv::input::pad_direction({NAN, 0.0f}, true), pv::input::PadDirection::kCentre);
}

TEST(StrokeGate, TrackingLossPausesInsteadOfPainting) {
    pv::input::StrokeGate g;
    const std::vector<std::pair<bool, bool>> in = {{false, true}, {true, true}, {true, true}, {true, false},
                                                   {true, false}, {true, true}, {false, true}};
    const std::vector<pv::input::StrokeEvent> want = {
        pv::input::StrokeEvent::kIdle,  pv::input::StrokeEvent::kBegin,  pv::input::StrokeEvent::kContinue,
        pv::input::StrokeEvent::kPause, pv::input::StrokeEvent::kPaused, pv::input::StrokeEvent::kResume,
        pv::input::StrokeEvent::kEnd};
    for (size_t i = 0; i < in.size(); ++i)
        EXPECT_EQ(g.update(in[i].first, in[i].second), want[i])
            << "step " << i << " got " << to_string(g.update(in[i].first, in[i].second));
}

TEST(StrokeGate, NoStrokeBeginsWhileUntracked) {
    pv::input::StrokeGate g;
    EXPECT_EQ(g.update(true, false), pv::input::StrokeEvent::kIdle);
    EXPECT_EQ(g.update(true, false), pv::input::StrokeEvent::kIdle);
    EXPECT_EQ(g.update(true, true), pv::input::StrokeEvent::kBegin);
    EXPECT_TRUE(g.painting());
    EXPECT_EQ(g.update(true, false), pv::input::StrokeEvent::kPause);
    EXPECT_FALSE(g.painting());
    EXPECT_EQ(g.update(false, false), pv::input::StrokeEvent::kEnd);
}

TEST(HandMapping, UnfocusedInputReadsAsReleased) {
    pv::input::HandMapping m;
    pv::input::HandInput hand;
    hand.grip_valid = true;
    hand.trigger = 1.0f;
    hand.trackpad = {0.0f, 1.0f};
    hand.trackpad_touch = true;
    EXPECT_EQ(m.update(hand, true), pv::input::StrokeEvent::kBegin);
    EXPECT_EQ(m.pad, pv::input::PadDirection::kUp);
    EXPECT_EQ(m.update(hand, false), pv::input::StrokeEvent::kEnd);
    EXPECT_EQ(m.pad, pv::input::PadDirection::kNone);
}

}  // namespace
