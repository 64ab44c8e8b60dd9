#include "polyvox/render/resolution_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pv::render {

double frame_budget_ms(int hz) { return 1000.0 / double(hz > 0 ? hz : 60); }

ResolutionPolicy parse_resolution_scale(const std::string& text, double budget_ms) {
    ResolutionPolicy p;
    p.budget_ms = budget_ms;
    if (text == "auto") {
        p.adapt = true;
        return p;
    }
    // Digits and one point only: std::stof would take "0.5x", "inf" or "nan".
    const bool plain =
        !text.empty() && text.size() <= 8 &&
        std::all_of(text.begin(), text.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.'; }) &&
        std::count(text.begin(), text.end(), '.') <= 1 && text != ".";
    const float value = plain ? std::stof(text) : -1.0f;
    if (!(value >= ResolutionController::kMinScale && value <= 1.0f)) {
        char what[160];
        std::snprintf(what, sizeof what,
                      "must be auto or a number from %.2f to 1 (the trace's scale per axis), not \"%s\"",
                      double(ResolutionController::kMinScale), text.substr(0, 32).c_str());
        throw std::invalid_argument(what);
    }
    p.pinned = value;
    return p;
}

std::string describe_scale(float scale, bool adapting) {
    char text[48];
    std::snprintf(text, sizeof text, "render scale %d %%%s", int(std::lround(scale * 100.0f)),
                  adapting ? "" : " (pinned)");
    return text;
}

ResolutionController::ResolutionController(const ResolutionPolicy& policy) { set_policy(policy); }

void ResolutionController::set_policy(const ResolutionPolicy& policy) {
    policy_ = policy;
    const float pinned = std::clamp(policy.pinned, kMinScale, 1.0f);
    // Adapting starts at the largest step no larger than the pinned scale.
    int step = 0;
    while (step + 1 < int(kSteps.size()) && kSteps[size_t(step)] > pinned) ++step;
    go_to(step);
    if (!policy.adapt) scale_ = pinned;
    grow_after_ = kGrowAfter;
}

void ResolutionController::go_to(int step) {
    step_ = step;
    scale_ = kSteps[size_t(step)];
    over_ = 0;
    headroom_ = 0;
}

float ResolutionController::update(double frame_ms, float drawn_at) {
    if (!policy_.adapt || drawn_at != scale_ || !std::isfinite(frame_ms) || frame_ms < 0.0) return scale_;
    ++since_grow_;
    ++since_shrink_;
    const double budget = policy_.budget_ms;
    if (frame_ms > budget) {
        over_min_ms_ = over_ == 0 ? frame_ms : std::min(over_min_ms_, frame_ms);
        ++over_;
        headroom_ = 0;
    } else {
        over_ = 0;
        // Headroom, and the next step up (about (next / scale)^2 the cost) predicted to fit too.
        const float next = step_ > 0 ? kSteps[size_t(step_ - 1)] : scale_;
        const double growth = double(next) * double(next) / (double(scale_) * double(scale_));
        if (step_ > 0 && frame_ms <= (1.0 - kHeadroom) * budget && frame_ms * growth <= kGrowFits * budget)
            ++headroom_;
        else
            headroom_ = 0;
    }

    const int last = int(kSteps.size()) - 1;
    if (over_ >= kShrinkAfter && step_ < last) {
        // Down to the step where the fastest of the slow frames would have fitted, at least one.
        const double fits = double(scale_) * std::sqrt(kGrowFits * budget / over_min_ms_);
        int step = step_ + 1;
        while (step<last&& double(kSteps[size_t(step)])> fits) ++step;
        // A step up that did not hold: wait longer before the next one.
        if (since_grow_ <= 2 * grow_after_) grow_after_ = std::min(2 * grow_after_, kMaxGrowAfter);
        go_to(step);
        since_shrink_ = 0;
    } else if (step_ > 0 && headroom_ >= grow_after_) {
        go_to(step_ - 1);
        since_grow_ = 0;
    }
    // A long calm: back to the quick wait.
    if (since_shrink_ > 4 * kMaxGrowAfter) grow_after_ = kGrowAfter;
    return scale_;
}

}  // namespace pv::render
