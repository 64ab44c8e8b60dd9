#include "polyvox/input/input_mapping.h"

#include <cassert>
#include <cmath>

namespace pv::input {

const char* to_string(PadDirection direction) {
    switch (direction) {
        case PadDirection::kNone:
            return "none";
        case PadDirection::kCentre:
            return "centre";
        case PadDirection::kUp:
            return "up";
        case PadDirection::kDown:
            return "down";
        case PadDirection::kLeft:
            return "left";
        case PadDirection::kRight:
            return "right";
    }
    return "?";
}

const char* to_string(InputSource source) {
    switch (source) {
        case InputSource::kNone:
            return "none";
        case InputSource::kOpenXr:
            return "openxr";
        case InputSource::kDesktop:
            return "desktop";
        case InputSource::kScripted:
            return "scripted";
    }
    return "?";
}

const char* to_string(StrokeEvent event) {
    switch (event) {
        case StrokeEvent::kIdle:
            return "idle";
        case StrokeEvent::kBegin:
            return "begin";
        case StrokeEvent::kContinue:
            return "continue";
        case StrokeEvent::kPause:
            return "pause";
        case StrokeEvent::kPaused:
            return "paused";
        case StrokeEvent::kResume:
            return "resume";
        case StrokeEvent::kEnd:
            return "end";
    }
    return "?";
}

TriggerButton::TriggerButton(const TriggerDesc& desc)
    : press_(desc.press > 0.0f ? desc.press : 0.55f), release_(desc.release > 0.0f ? desc.release : 0.35f) {
    assert(release_ < press_ && "TriggerDesc: release must be below press, or there is no hysteresis");
}

bool TriggerButton::update(float value) {
    if (pressed_) {
        if (value < release_) pressed_ = false;
    } else if (value >= press_) {
        pressed_ = true;
    }
    return pressed_;
}

PadDirection pad_direction(glm::vec2 pad, bool touched, float dead_zone) {
    if (!touched) return PadDirection::kNone;
    const float radius = dead_zone > 0.0f ? dead_zone : 0.3f;
    if (!(glm::dot(pad, pad) > radius * radius)) return PadDirection::kCentre;  // also NaN
    if (std::fabs(pad.y) >= std::fabs(pad.x)) return pad.y > 0.0f ? PadDirection::kUp : PadDirection::kDown;
    return pad.x > 0.0f ? PadDirection::kRight : PadDirection::kLeft;
}

StrokeEvent StrokeGate::update(bool trigger_pressed, bool pose_valid) {
    switch (state_) {
        case State::kIdle:
            if (trigger_pressed && pose_valid) {
                state_ = State::kPainting;
                return StrokeEvent::kBegin;
            }
            return StrokeEvent::kIdle;
        case State::kPainting:
            if (!trigger_pressed) {
                state_ = State::kIdle;
                return StrokeEvent::kEnd;
            }
            if (!pose_valid) {
                state_ = State::kPaused;
                return StrokeEvent::kPause;
            }
            return StrokeEvent::kContinue;
        case State::kPaused:
            if (!trigger_pressed) {
                state_ = State::kIdle;
                return StrokeEvent::kEnd;
            }
            if (pose_valid) {
                state_ = State::kPainting;
                return StrokeEvent::kResume;
            }
            return StrokeEvent::kPaused;
    }
    return StrokeEvent::kIdle;
}

StrokeEvent HandMapping::update(const HandInput& hand, bool focused) {
    const bool pressed = trigger.update(focused ? hand.trigger : 0.0f);
    pad = focused ? pad_direction(hand.trackpad, hand.trackpad_touch || hand.trackpad_click)
                  : PadDirection::kNone;
    event = stroke.update(pressed, hand.grip_valid);
    return event;
}

}  // namespace pv::input
