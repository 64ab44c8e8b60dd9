// resolution_scale.h — the cone trace's adaptive resolution (docs/renderer.md, "Adaptive
// resolution"). The trace is drawn into a target `scale` times the eye's width and height and
// upscaled to the eye; the controller picks the scale from measured frame times, with hysteresis
// so that it settles instead of oscillating. Plain C++: no GL, tested alone.
#pragma once

#include <array>
#include <string>

namespace pv::render {

// How the scale is chosen. The default is a pinned full scale, so headless modes, replays and
// tests draw exactly what they always did; the headset and the desktop window turn adaptation on.
struct ResolutionPolicy {
    bool adapt = false;                // false: the scale stays at `pinned`
    float pinned = 1.0f;               // the scale while not adapting; where adapting starts
    double budget_ms = 1000.0 / 90.0;  // the frame period: 90 Hz in the headset, the display's on
                                       // the desktop
};

// The frame period of a display refreshing at `hz` (0 or less: unknown, taken as 60 Hz).
double frame_budget_ms(int hz);

// "auto" (adapt, starting at full scale) or a number in [kMinScale, 1] (pinned), as the
// --render-scale option takes it; `budget_ms` is carried into the policy. Throws
// std::invalid_argument saying what was expected.
ResolutionPolicy parse_resolution_scale(const std::string& text, double budget_ms);

// "render scale 70 %", or "render scale 70 % (pinned)": what the window title and status show.
std::string describe_scale(float scale, bool adapting);

class ResolutionController {
public:
    // The scales it steps through; the scale applies to each axis, so 0.5 traces a quarter of
    // the pixels.
    static constexpr std::array<float, 7> kSteps{1.0f, 0.85f, 0.7f, 0.6f, 0.5f, 0.42f, 0.35f};
    static constexpr float kMinScale = 0.35f;
    static constexpr int kShrinkAfter = 3;     // consecutive frames over budget: a step down (or
                                               // more, to where the fastest of them would fit)
    static constexpr int kGrowAfter = 30;      // consecutive frames with headroom: one step up
    static constexpr int kMaxGrowAfter = 240;  // the wait after growing failed repeatedly
    static constexpr double kHeadroom = 0.25;  // a frame with headroom is under 75 % of the budget
    static constexpr double kGrowFits = 0.9;   // ... and predicted under 90 % at the next step

    explicit ResolutionController(const ResolutionPolicy& policy = {});

    void set_policy(const ResolutionPolicy& policy);
    const ResolutionPolicy& policy() const { return policy_; }

    // One frame's measured time, and the scale that frame was drawn at. Measurements arrive a
    // frame or two late; those of frames drawn at another scale than the current one say nothing
    // about it and are ignored. Returns the scale to draw the next frame at.
    float update(double frame_ms, float drawn_at);

    float scale() const { return scale_; }
    bool adapting() const { return policy_.adapt; }

private:
    void go_to(int step);

    ResolutionPolicy policy_;
    int step_ = 0;  // index into kSteps while adapting
    float scale_ = 1.0f;
    int over_ = 0;              // consecutive frames over budget
    double over_min_ms_ = 0.0;  // the fastest of them
    int headroom_ = 0;          // consecutive frames with headroom
    int grow_after_ = kGrowAfter;
    int since_grow_ = 1 << 20;    // frames since the last step up
    int since_shrink_ = 1 << 20;  // frames since the last step down
};

}  // namespace pv::render
