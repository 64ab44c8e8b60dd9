// The adaptive-resolution controller alone, fed made-up frame times (no GL, no clock): it shrinks
// under sustained misses, not for one spike; grows back with headroom; settles instead of
// oscillating; never leaves [kMinScale, 1]; a pinned scale never moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "polyvox/render/resolution_scale.h"

namespace pv::render::test {
namespace {

using C = ResolutionController;

ResolutionPolicy adapting(double budget_ms) {
    ResolutionPolicy p;
    p.adapt = true;
    p.budget_ms = budget_ms;
    return p;
}

// A renderer whose frame costs fixed_ms + full_ms * scale^2 (the trace scales with pixels).
struct Model {
    double fixed_ms, full_ms;
    double at(float s) const { return fixed_ms + full_ms * double(s) * double(s); }
};

// Runs `frames` frames, each measured at the scale it was drawn at; returns the scale changes.
int run(C& c, const Model& m, int frames) {
    int changes = 0;
    for (int f = 0; f < frames; ++f) {
        const float s = c.scale();
        if (c.update(m.at(s), s) != s) ++changes;
    }
    return changes;
}

TEST(ResolutionController, StartsAtFullScaleAndStaysThereWithHeadroom) {
    C c(adapting(11.1));
    EXPECT_EQ(c.scale(), 1.0f);
    EXPECT_EQ(run(c, {1.0, 4.0}, 500), 0);
    EXPECT_EQ(c.scale(), 1.0f);
}

TEST(ResolutionController, OneSpikeOrTwoApartDoNotShrink) {
    C c(adapting(11.1));
    for (int f = 0; f < 200; ++f) {
        const double ms = (f % 10 == 0 || f % 10 == 2) ? 80.0 : 5.0;  // spikes, never 3 in a row
        EXPECT_EQ(c.update(ms, c.scale()), 1.0f) << "frame " << f;
    }
    // Two in a row are not enough either.
    c.update(50.0, 1.0f);
    EXPECT_EQ(c.update(50.0, 1.0f), 1.0f);
}

TEST(ResolutionController, SustainedMissesShrinkAfterThreeFrames) {
    C c(adapting(11.1));
    c.update(12.0, 1.0f);
    c.update(12.0, 1.0f);
    EXPECT_EQ(c.scale(), 1.0f);
    c.update(12.0, 1.0f);
    // 12 ms at full scale: 0.85 (0.72 of the pixels, 8.7 ms) is the largest step that fits.
    EXPECT_EQ(c.scale(), 0.85f);
}

TEST(ResolutionController, FarOverBudgetGoesStraightToWhereItFits) {
    C c(adapting(1000.0 / 60.0));
    for (int f = 0; f < 3; ++f) c.update(70.0, 1.0f);
    // sqrt(0.9 * 16.7 / 70) = 0.46: the first step at or below it.
    EXPECT_EQ(c.scale(), 0.42f);
}

TEST(ResolutionController, FramesDrawnAtAnotherScaleAreIgnored) {
    C c(adapting(11.1));
    for (int f = 0; f < 3; ++f) c.update(30.0, 1.0f);
    const float s = c.scale();
    ASSERT_LT(s, 1.0f);
    // Late results of frames drawn at full scale arrive: they say nothing about `s`.
    for (int f = 0; f < 10; ++f) EXPECT_EQ(c.update(30.0, 1.0f), s);
}

TEST(ResolutionController, NeverLeavesItsRange) {
    C c(adapting(11.1));
    for (int f = 0; f < 300; ++f) {
        c.update(1e6, c.scale());
        EXPECT_GE(c.scale(), C::kMinScale);
        EXPECT_LE(c.scale(), 1.0f);
    }
    EXPECT_EQ(c.scale(), C::kMinScale);
    for (int f = 0; f < 3000; ++f) {
        c.update(0.0, c.scale());
        EXPECT_GE(c.scale(), C::kMinScale);
        EXPECT_LE(c.scale(), 1.0f);
    }
    EXPECT_EQ(c.scale(), 1.0f);
    // Nonsense measurements change nothing.
    EXPECT_EQ(c.update(-1.0, 1.0f), 1.0f);
}

TEST(ResolutionController, GrowsBackOneStepAfterThirtyFramesOfHeadroom) {
    C c(adapting(11.1));
    for (int f = 0; f < 3; ++f) c.update(40.0, 1.0f);
    const float low = c.scale();
    ASSERT_LT(low, 0.7f);
    // The load is gone: 1 ms a frame.
    for (int f = 0; f < C::kGrowAfter - 1; ++f) EXPECT_EQ(c.update(1.0, low), low) << "frame " << f;
    const float up = c.update(1.0, low);
    EXPECT_GT(up, low);
    const auto i = std::find(C::kSteps.begin(), C::kSteps.end(), low) - C::kSteps.begin();
    EXPECT_EQ(up, C::kSteps[size_t(i - 1)]);  // one step
    // And on, a step every thirty frames, to full scale.
    run(c, {0.5, 0.5}, 10 * C::kGrowAfter);
    EXPECT_EQ(c.scale(), 1.0f);
}

TEST(ResolutionController, DoesNotGrowIntoAStepPredictedToMiss) {
    // At 0.85 the frame takes 7.8 ms of 11.1 (70 %: headroom), but 1.0 would take ~10.8 ms,
    // over 90 % of the budget: it stays.
    C c(adapting(11.1));
    for (int f = 0; f < 3; ++f) c.update(12.0, 1.0f);
    ASSERT_EQ(c.scale(), 0.85f);
    const Model m{0.0, 10.8};
    EXPECT_EQ(run(c, m, 1000), 0);
    EXPECT_EQ(c.scale(), 0.85f);
}

TEST(ResolutionController, SettlesUnderASteadyLoadWithoutOscillating) {
    // Loads between the steps' costs, the cases that could make it step up and down for ever.
    for (double full_ms : {9.0, 11.5, 14.0, 17.0, 23.0, 31.0, 45.0, 70.0}) {
        C c(adapting(11.1));
        const Model m{0.8, full_ms};
        run(c, m, 100);  // settling
        const int changes = run(c, m, 2000);
        EXPECT_LE(changes, 2) << full_ms << " ms at full scale";
        // Where it settles, the frame fits the budget, unless even the smallest step does not.
        if (m.at(C::kMinScale) <= 11.1) {
            EXPECT_LE(m.at(c.scale()), 11.1) << full_ms;
        }
    }
}

TEST(ResolutionController, AStepUpThatMissesMakesTheNextWaitLonger) {
    // The model lies: growing looks safe from below, but the larger step misses (a cost that
    // does not scale with pixels, appearing only there). Each failed try doubles the wait.
    C c(adapting(10.0));
    for (int f = 0; f < 3; ++f) c.update(11.0, 1.0f);
    ASSERT_EQ(c.scale(), 0.85f);
    int grows = 0;
    for (int f = 0; f < 2000; ++f) {
        const float s = c.scale();
        const float next = c.update(s == 1.0f ? 11.0 : 4.0, s);
        grows += next > s;
    }
    // With the wait fixed at 30 frames this would grow ~60 times; doubling to 240 caps it at ~10.
    EXPECT_LE(grows, 12);
    EXPECT_GE(grows, 2);
}

TEST(ResolutionController, APinnedScaleNeverMoves) {
    ResolutionPolicy p;
    p.adapt = false;
    p.pinned = 0.5f;
    C c(p);
    EXPECT_EQ(c.scale(), 0.5f);
    EXPECT_FALSE(c.adapting());
    for (double ms : {1e6, 0.0, 50.0, 0.1}) EXPECT_EQ(c.update(ms, 0.5f), 0.5f);
    // Pins outside the range are brought into it.
    p.pinned = 0.1f;
    c.set_policy(p);
    EXPECT_EQ(c.scale(), C::kMinScale);
    p.pinned = 3.0f;
    c.set_policy(p);
    EXPECT_EQ(c.scale(), 1.0f);
}

TEST(ResolutionScaleOption, AutoOrANumberInRange) {
    const ResolutionPolicy a = parse_resolution_scale("auto", 16.7);
    EXPECT_TRUE(a.adapt);
    EXPECT_DOUBLE_EQ(a.budget_ms, 16.7);
    const ResolutionPolicy half = parse_resolution_scale("0.5", 16.7);
    EXPECT_FALSE(half.adapt);
    EXPECT_EQ(half.pinned, 0.5f);
    EXPECT_EQ(parse_resolution_scale("1", 16.7).pinned, 1.0f);
    for (const char* bad : {"", "0.2", "1.5", "0.5x", "nan", "inf", "-0.5", ".", "0..5", "1e-1", "AUTO"}) {
        try {
            parse_resolution_scale(bad, 16.7);
            ADD_FAILURE() << "accepted \"" << bad << "\"";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("auto or a number from 0.35 to 1"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_EQ(describe_scale(0.7f, true), "render scale 70 %");
    EXPECT_EQ(describe_scale(0.5f, false), "render scale 50 % (pinned)");
    EXPECT_DOUBLE_EQ(frame_budget_ms(0), 1000.0 / 60.0);
    EXPECT_DOUBLE_EQ(frame_budget_ms(90), 1000.0 / 90.0);
}

}  // namespace
}  // namespace pv::render::test
