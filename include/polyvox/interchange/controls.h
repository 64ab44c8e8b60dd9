// controls.h — the Interchange's one pure function (design 4.5.2): this frame's input and the
// current state in, the next state and the engine commands out. No GPU, no OpenXR, no clock:
// everything it needs is in its arguments, so sessions replay and test exactly.
//
// Strokes: the painting hand's trigger (with hysteresis) begins a stroke with a dab at the tip,
// every frame while held adds a segment from the previous tip to the current one, and release
// ends it; a tracking loss pauses the stroke (no segment across the gap). Weight is the trigger's
// value, speed the tip's motion; segments longer than half the tip's smallest extent are split,
// with the orientation interpolated, so fast strokes follow the controller's path.
// Straight lines: when the other hand's trigger is held as the painting trigger is pressed, the
// stroke is a straight line: a dab at the press, nothing while it is held, and at the release the
// segment from the press to the tip (at the press's orientation, in at most kMaxLinePieces
// pieces), so the line is as long as the arm moved, however it moved in between.
// Navigation (navigation.h): hand poses arrive in tracking (stage) space; the state's navigation
// places the world in it. Strokes are painted in the world: the tip is taken into the world and
// the brush's extents, which are the artist's (stage) metres, are divided by the world's scale.
// Grabs (ControlSettings::grab): by default the grips grab the world: one grip drags it, two
// also scale it (kMinWorldScale..kMaxWorldScale) and turn it about their midpoint. With
// GrabTarget::kLayer they move the selected layer instead: one hand rigidly, two also scaling and
// rotating it about the midpoint. The jump and speed bounds are checked in stage space, where
// hands move as hands do, whatever the world's scale.
//
// Bad input from the runtime or the hand (issue 14). A pose flagged valid is still checked:
//  - A pose whose position is not finite or beyond kMaxPositionMagnitude (100 km on any axis: no
//    tracking space comes near, and there a float's spacing, 8 mm, exceeds the thinnest tip), or
//    whose quaternion is not finite or more than kMaxQuaternionError (0.1) from unit length, is
//    refused. If either the aim or the grip pose of a hand is refused, the hand counts as untracked
//    this frame (both poses), exactly as if the runtime had flagged it: a stroke pauses and resumes
//    from the next good pose with no segment across the gap, and a grab by that hand lets go (it
//    restarts, from the layer as it is, when the pose is good again). Quaternions within the bound
//    are normalised before use. 0.1 is far beyond float round-off and a runtime's normalisation
//    drift (~1e-6), yet catches a zero, doubled or half-written quaternion. The head is not read.
//  - A jump: between consecutive tracked frames the tip (painting) or a gripping hand's grip pose
//    (grabs) may move at most kMaxHandSpeed (20 m/s) times the time between the frames, and never
//    more than kMaxFrameStep (0.5 m), however long the frame. A human hand peaks around 5-10 m/s in
//    fast gestures and the tip, 6 cm ahead, adds little to that, so 20 m/s leaves a margin of two;
//    at 90 Hz that is 22 cm a frame. The absolute cap stops a long frame (a hitch, a suspended
//    app, a time stamp that does not advance) from excusing a huge jump: 0.5 m is a fast hand
//    (10 m/s) across a 50 ms hitch, about the reach of a forearm; a larger move in one frame is
//    not a path we can follow anyway. A jump ends the stroke and begins a new one at the new pose
//    (a BEGIN dab there; no haptic pulse, stroke_began stays false), and restarts a grab at the
//    new pose (no TransformLayer that frame), so the layer never follows the jump.
//  - A segment is split into at most kMaxSegmentPieces (256) pieces. The menu's thinnest tip is
//    5 mm (pieces of 2.5 mm), so the longest segment the jump bound lets through (0.5 m) needs 200
//    pieces and always fits; a thinner tip (from a script or a file) moving faster than 256 pieces
//    a frame gets the same treatment as a jump. split_segment refuses (returns nothing for) a
//    segment that needs more, or has a non-finite end, so no frame loops over a huge segment.
//  - Two-hand grabs scale and turn only while the hands are at least kMinGrabSpan (2 cm) apart,
//    at the start and now (two controllers' grip poses cannot be closer than that); nearer, the
//    layer follows the midpoint only, so no division by a tiny distance. A transform that still
//    came out non-finite or with a non-positive voxel size is never sent (the grab restarts).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "polyvox/input/input_frame.h"
#include "polyvox/input/input_mapping.h"
#include "polyvox/interchange/commands.h"
#include "polyvox/interchange/navigation.h"

namespace pv::interchange {

// The bounds on bad input (see the top of this file).
inline constexpr float kMaxQuaternionError = 0.1f;    // | |q| - 1 | beyond this: the pose is refused
inline constexpr float kMaxPositionMagnitude = 1e5f;  // m from the origin on an axis, or refused
inline constexpr float kMaxHandSpeed = 20.0f;         // m/s between consecutive frames
inline constexpr float kMaxFrameStep = 0.5f;          // m in one frame, however long the frame
inline constexpr int kMaxSegmentPieces = 256;         // pieces split_segment may make of one segment
inline constexpr float kMinGrabSpan = 0.02f;          // m between the hands for a two-hand scale/turn
inline constexpr int kMaxLinePieces = 16;             // pieces of a straight line's one segment
inline constexpr float kStraightLineTrigger = 0.5f;   // the other hand's trigger beyond this: a line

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

// What the grips move.
enum class GrabTarget : uint8_t { kWorld, kLayer };

struct ControlSettings {
    input::Hand painting_hand = input::Hand::kRight;
    GrabTarget grab = GrabTarget::kWorld;
    bool free_turn = false;          // a two-hand world grab turns about every axis, not only the vertical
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
    bool trigger_taken = false;  // the dropper has this press of the trigger
};

struct ControlContext {
    Brush brush;
    std::optional<Layer> layer;  // the selected layer as it is now (for painting and grabs)
    ControlSettings settings;
    MenuFocus menu;
};

struct ControlState {
    std::array<input::HandMapping, input::kHandCount> hands{};
    Navigation navigation;  // where the world is in the room
    // The open stroke.
    bool stroke_open = false;
    glm::vec3 last_tip{0.0f};        // in the world (where the last segment ended)
    glm::vec3 last_tip_stage{0.0f};  // the same tip in the room, for the jump bounds
    glm::quat last_orientation{1.0f, 0.0f, 0.0f, 0.0f};
    int64_t last_time_ns = 0;       // the previous frame's time
    bool last_tip_tracked = false;  // last_tip is from the previous frame (tracked then)
    // A straight-line stroke: where and how the tip was at its press.
    bool straight = false;
    glm::vec3 line_start{0.0f};
    glm::quat line_orientation{1.0f, 0.0f, 0.0f, 0.0f};
    // The grab: which hands hold grip, and where they and the layer were when it (re)started.
    std::array<bool, input::kHandCount> gripping{};
    std::array<input::Pose, input::kHandCount> grab_hand{};
    Layer grab_layer;
    Navigation grab_navigation;
    GrabTarget grab_target = GrabTarget::kWorld;             // what the grab under way moves
    std::array<input::Pose, input::kHandCount> last_grip{};  // the previous frame's grip poses
};

struct ControlStep {
    ControlState state;
    std::vector<Command> commands;
    bool stroke_began = false;  // for a haptic pulse
};

ControlStep step(ControlState state, const input::InputFrame& input, const ControlContext& context);

// Whether a pose flagged valid can be used: a finite position within kMaxPositionMagnitude and a
// finite quaternion within kMaxQuaternionError of unit length.
bool usable_pose(const input::Pose& pose);
// Whether a hand can have moved from `from` to `to` in `dt_ns` (the time between two frames):
// no faster than kMaxHandSpeed and no farther than kMaxFrameStep (only the latter when dt_ns <= 0).
bool plausible_motion(glm::vec3 from, glm::vec3 to, int64_t dt_ns);

// The brush tip's pose for a hand, in stage space: ahead of the aim pose (the grip pose when aim
// is not tracked).
input::Pose tip_pose(const input::HandInput& hand, float tip_offset);

// Splits a segment into equal pieces no longer than `max_length`, orientations slerped from
// `from` to the segment's own; the first piece keeps the phase, the others are MIDDLE (an END
// segment's last piece is END). A segment that would need more than `max_pieces` pieces, or whose
// ends are not finite, is refused: the result is empty (and nothing was looped over).
std::vector<PaintSegment> split_segment(const PaintSegment& segment, glm::quat from, float max_length,
                                        int max_pieces = kMaxSegmentPieces);

}  // namespace pv::interchange
