// input_mapping.h — from raw controller values to what the Interchange acts on: the trigger as a
// button with hysteresis, the trackpad as a direction, and the stroke gate that pauses painting
// while a controller is not tracked. Pure functions and small state machines; no OpenXR.
#pragma once

#include <glm/glm.hpp>

#include "polyvox/input/input_frame.h"

namespace pv::input {

// The trigger is "pressed" once it passes `press` and stays pressed until it falls below `release`,
// so a finger resting near one threshold does not start and stop strokes every frame.
struct TriggerDesc {
    float press = 0.0f;    // 0: 0.55
    float release = 0.0f;  // 0: 0.35; must be below press
};

class TriggerButton {
public:
    TriggerButton() : TriggerButton(TriggerDesc{}) {}
    explicit TriggerButton(const TriggerDesc& desc);
    // Feeds this frame's value; returns whether the trigger counts as pressed now.
    bool update(float value);
    bool pressed() const { return pressed_; }
    float press_threshold() const { return press_; }
    float release_threshold() const { return release_; }

private:
    float press_, release_;
    bool pressed_ = false;
};

// The pad's direction: kNone when not touched (and not clicked), kCentre inside the dead zone
// (radius `dead_zone`, 0: 0.3), else the nearest of the four axes (ties go to up/down).
PadDirection pad_direction(glm::vec2 pad, bool touched, float dead_zone = 0.0f);

// What painting should do this frame with one hand.
enum class StrokeEvent : uint8_t {
    kIdle,      // not painting
    kBegin,     // trigger pressed while tracked: a new stroke (haptic pulse)
    kContinue,  // painting
    kPause,     // tracking lost mid-stroke: stop adding segments, keep the stroke open
    kPaused,    // still lost
    kResume,    // tracked again with the trigger still held: continue from the new pose
    kEnd,       // trigger released (tracked or not): the stroke is finished
};
const char* to_string(StrokeEvent event);

// Turns (trigger pressed, pose valid) into stroke events, so an invalid pose never becomes a segment.
class StrokeGate {
public:
    StrokeEvent update(bool trigger_pressed, bool pose_valid);
    bool painting() const { return state_ == State::kPainting; }

private:
    enum class State { kIdle, kPainting, kPaused } state_ = State::kIdle;
};

// One hand's button and gate state, fed once per frame from an InputFrame.
struct HandMapping {
    TriggerButton trigger;
    StrokeGate stroke;
    PadDirection pad = PadDirection::kNone;
    StrokeEvent event = StrokeEvent::kIdle;

    // Uses the grip pose's validity for the gate. Input that is not focused reads as released.
    StrokeEvent update(const HandInput& hand, bool focused);
};

}  // namespace pv::input
