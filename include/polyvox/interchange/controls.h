// controls.h — the Interchange's one pure function (design 4.5.2): this frame's input and the
// current state in, the next state and the engine commands out. No GPU, no OpenXR, no clock:
// everything it needs is in its arguments, so sessions replay and test exactly.
//
// Strokes: the painting hand's trigger (with hysteresis) begins a stroke with a dab at the tip,
// every frame while held adds a segment from the previous tip to the current one, and release
// ends it; a tracking loss pauses the stroke (no segment across the gap). Weight is the trigger's
// value, speed the tip's motion; segments longer than half the tip's smallest extent are split,
// with the orientation interpolated, so fast strokes follow the controller's path.
// Grabs: grip on one hand moves the selected layer rigidly with that hand; grips on both hands
// also scale and rotate it about the midpoint between them.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "polyvox/input/input_frame.h"
#include "polyvox/input/input_mapping.h"
#include "polyvox/interchange/commands.h"

namespace pv::interchange {

// How the trigger's travel becomes the stroke's weight (the brush's response on the menu).
enum class WeightCurve : uint8_t {
    kConstant,  // always `weight`
    kLinear,    // weight * trigger
    kSoft,      // weight * trigger^2: fine control near the start of the travel
};
struct WeightResponse {
    WeightCurve curve = WeightCurve::kLinear;
    float weight = 1.0f;
};
// The weight for a trigger value (clamped to 0..1).
float stroke_weight(const WeightResponse& response, float trigger);

struct ControlSettings {
    input::Hand painting_hand = input::Hand::kRight;
    WeightResponse weight;           // default: the trigger's value
    float tip_offset = 0.06f;        // metres ahead of the aim pose along its -z
    float max_segment_share = 0.5f;  // longest segment, as a share of the tip's smallest extent
};

// What the menu does with the painting hand this frame. While the laser points at the panel or
// the panel is being carried, the painting hand's trigger belongs to the menu: it does not paint
// (a stroke under way ends as if released).
struct MenuFocus {
    bool pointer_on_panel = false;
    bool panel_moving = false;
};

struct ControlContext {
    Brush brush;
    std::optional<Layer> layer;  // the selected layer as it is now (for painting and grabs)
    ControlSettings settings;
    MenuFocus menu;
};

struct ControlState {
    std::array<input::HandMapping, input::kHandCount> hands{};
    // The open stroke.
    bool stroke_open = false;
    glm::vec3 last_tip{0.0f};
    glm::quat last_orientation{1.0f, 0.0f, 0.0f, 0.0f};
    int64_t last_time_ns = 0;
    // The grab: which hands hold grip, and where they and the layer were when it (re)started.
    std::array<bool, input::kHandCount> gripping{};
    std::array<input::Pose, input::kHandCount> grab_hand{};
    Layer grab_layer;
};

struct ControlStep {
    ControlState state;
    std::vector<Command> commands;
    bool stroke_began = false;  // for a haptic pulse
};

ControlStep step(ControlState state, const input::InputFrame& input, const ControlContext& context);

// The brush tip's pose for a hand: ahead of the aim pose (the grip pose when aim is not tracked).
input::Pose tip_pose(const input::HandInput& hand, float tip_offset);

// Splits a segment into equal pieces no longer than `max_length`, orientations slerped from
// `from` to the segment's own; the first piece keeps the phase, the others are MIDDLE.
std::vector<PaintSegment> split_segment(const PaintSegment& segment, glm::quat from, float max_length);

}  // namespace pv::interchange
