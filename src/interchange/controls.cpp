#include "polyvox/interchange/controls.h"

#include <algorithm>
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

namespace pv::interchange {
namespace {

bool hand_tracked(const input::HandInput& hand) { return hand.aim_valid || hand.grip_valid; }

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::quat q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// The frame with every hand whose aim or grip pose is unusable marked untracked (both poses), and
// the usable quaternions normalised.
input::InputFrame checked(const input::InputFrame& raw) {
    input::InputFrame input = raw;
    for (input::HandInput& h : input.hands) {
        if ((h.aim_valid && !usable_pose(h.aim)) || (h.grip_valid && !usable_pose(h.grip))) {
            h.aim_valid = h.grip_valid = false;
            continue;
        }
        if (h.aim_valid) h.aim.orientation = glm::normalize(h.aim.orientation);
        if (h.grip_valid) h.grip.orientation = glm::normalize(h.grip.orientation);
    }
    return input;
}

// The layer moved by the rigid motion of one hand from `before` to `now`.
Layer follow_one_hand(const Layer& start, const input::Pose& before, const input::Pose& now) {
    const glm::quat turn = glm::normalize(now.orientation * glm::inverse(before.orientation));
    Layer l = start;
    l.position = now.position + turn * (start.position - before.position);
    l.orientation = glm::normalize(turn * start.orientation);
    return l;
}

// The layer moved, turned and scaled as the segment between two hands was.
Layer follow_two_hands(const Layer& start, const input::Pose& l0, const input::Pose& r0,
                       const input::Pose& l1, const input::Pose& r1) {
    const glm::vec3 v0 = r0.position - l0.position, v1 = r1.position - l1.position;
    const float d0 = glm::length(v0), d1 = glm::length(v1);
    const glm::vec3 m0 = 0.5f * (l0.position + r0.position), m1 = 0.5f * (l1.position + r1.position);
    Layer l = start;
    if (!(d0 >= kMinGrabSpan && d1 >= kMinGrabSpan)) {
        // Too near for a direction or a ratio to mean anything: follow the midpoint only.
        l.position = start.position + (m1 - m0);
        return l;
    }
    const float scale = d1 / d0;
    const glm::quat turn = glm::rotation(v0 / d0, v1 / d1);
    l.position = m1 + turn * (scale * (start.position - m0));
    l.orientation = glm::normalize(turn * start.orientation);
    l.voxel_size = start.voxel_size * scale;
    return l;
}

bool usable_transform(const Layer& l) {
    return finite(l.position) && finite(l.orientation) && std::isfinite(l.voxel_size) && l.voxel_size > 0.0f;
}

}  // namespace

bool usable_pose(const input::Pose& pose) {
    if (!finite(pose.position) || !finite(pose.orientation)) return false;
    const glm::vec3 p = pose.position;
    if (!(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) <= kMaxPositionMagnitude)) return false;
    const float length = glm::length(pose.orientation);
    return std::fabs(length - 1.0f) <= kMaxQuaternionError;
}

bool plausible_motion(glm::vec3 from, glm::vec3 to, int64_t dt_ns) {
    // In double: a float length overflows to inf past ~1e19 m (and inf fails the test, as NaN does).
    const double distance = glm::length(glm::dvec3(to) - glm::dvec3(from));
    if (!(distance <= double(kMaxFrameStep))) return false;
    return dt_ns <= 0 || distance <= double(kMaxHandSpeed) * double(dt_ns) * 1e-9;
}

input::Pose tip_pose(const input::HandInput& hand, float tip_offset) {
    const input::Pose& base = hand.aim_valid ? hand.aim : hand.grip;
    input::Pose tip = base;
    tip.position = base.position + base.orientation * glm::vec3(0.0f, 0.0f, -tip_offset);
    return tip;
}

std::vector<PaintSegment> split_segment(const PaintSegment& segment, glm::quat from, float max_length,
                                        int max_pieces) {
    if (!finite(segment.p0) || !finite(segment.p1)) return {};
    // In float, as the pieces are cut (a length past ~1e19 m overflows to inf and is refused); the
    // count is compared with the bound before it becomes an int.
    const float length = glm::length(segment.p1 - segment.p0);
    const float needed = max_length > 0.0f ? std::max(1.0f, std::ceil(length / max_length)) : 1.0f;
    if (!(needed <= float(std::max(1, max_pieces)))) return {};
    const int pieces = static_cast<int>(needed);
    std::vector<PaintSegment> out;
    out.reserve(static_cast<size_t>(pieces));
    for (int i = 0; i < pieces; ++i) {
        const float t0 = float(i) / float(pieces), t1 = float(i + 1) / float(pieces);
        PaintSegment piece = segment;
        piece.p0 = glm::mix(segment.p0, segment.p1, t0);
        piece.p1 = glm::mix(segment.p0, segment.p1, t1);
        piece.orientation = glm::normalize(glm::slerp(from, segment.orientation, t1));
        if (i > 0) piece.phase = PV_PHASE_MIDDLE;
        out.push_back(piece);
    }
    if (segment.phase == PV_PHASE_END && pieces > 1)
        out.back().phase = PV_PHASE_END, out.front().phase = PV_PHASE_MIDDLE;
    return out;
}

float stroke_weight(const WeightResponse& response, float trigger) {
    const float t = std::clamp(trigger, 0.0f, 1.0f);
    switch (response.curve) {
        case WeightCurve::kConstant:
            return response.weight;
        case WeightCurve::kLinear:
            return response.weight * t;
        case WeightCurve::kSoft:
            return response.weight * t * t;
    }
    return response.weight;
}

ControlStep step(ControlState state, const input::InputFrame& raw, const ControlContext& context) {
    ControlStep out;
    const input::InputFrame input = checked(raw);  // a bad pose is an untracked hand
    const int64_t dt_ns = input.time_ns - state.last_time_ns;
    const ControlSettings& settings = context.settings;

    // --- Strokes, with the painting hand (whose trigger the menu may hold this frame).
    input::HandInput hand = input.hand(settings.painting_hand);
    if (context.menu.pointer_on_panel || context.menu.panel_moving || context.menu.trigger_taken)
        hand.trigger = 0.0f;
    input::HandMapping& mapping = state.hands[static_cast<int>(settings.painting_hand)];
    const input::StrokeEvent event = mapping.update(hand, input.focused);
    // The tip in the room (for the jump bounds) and in the world (where it paints), with the
    // brush's extents taken into the world too.
    const input::Pose tip_stage = tip_pose(hand, settings.tip_offset);
    const input::Pose tip = world_from_stage(state.navigation, tip_stage);
    Brush brush = context.brush;
    brush.extent /= state.navigation.scale;
    const float trigger = std::clamp(hand.trigger, 0.0f, 1.0f);
    const float weight = stroke_weight(settings.weight, trigger);
    const float smallest = std::min({brush.extent.x, brush.extent.y, brush.extent.z});
    const float max_length = settings.max_segment_share * smallest;

    // Adds the segment from the last tip to this one; false (and nothing added) when it would
    // need more than kMaxSegmentPieces pieces.
    const auto segment_to = [&](uint32_t phase) {
        PaintSegment s;
        s.layer = context.layer->id;
        s.brush = brush;
        s.p0 = state.last_tip;
        s.p1 = tip.position;
        s.orientation = tip.orientation;
        s.weight = weight;
        const double dt = double(input.time_ns - state.last_time_ns) * 1e-9;
        s.speed = dt > 0.0 ? float(glm::length(s.p1 - s.p0) / dt) : 0.0f;
        s.phase = phase;
        const std::vector<PaintSegment> pieces = split_segment(s, state.last_orientation, max_length);
        out.commands.insert(out.commands.end(), pieces.begin(), pieces.end());
        return !pieces.empty();
    };
    // A new stroke at the tip, with a dab there.
    const auto begin_here = [&] {
        state.stroke_open = true;
        state.last_tip = tip.position;
        state.last_tip_stage = tip_stage.position;
        state.last_orientation = tip.orientation;
        segment_to(PV_PHASE_BEGIN);
    };

    const bool can_paint = context.layer.has_value() && hand_tracked(hand);
    // Whether the tip can have come from the last one (a tip of the previous frame) as a hand moves.
    const bool follows = can_paint && state.last_tip_tracked &&
                         plausible_motion(state.last_tip_stage, tip_stage.position, dt_ns);
    switch (event) {
        case input::StrokeEvent::kBegin: {
            if (!can_paint) break;
            begin_here();  // a dab where the stroke starts
            out.stroke_began = true;
            const input::Hand other =
                settings.painting_hand == input::Hand::kLeft ? input::Hand::kRight : input::Hand::kLeft;
            state.straight = input.focused && input.hand(other).trigger > kStraightLineTrigger;
            state.line_start = tip.position;
            state.line_orientation = tip.orientation;
            break;
        }
        case input::StrokeEvent::kContinue:
            if (!state.stroke_open || !can_paint || state.straight) break;
            // A jump, or a move too long to split: end the stroke and begin another here (the
            // BEGIN ends the previous stroke in the engine).
            if (!follows || !segment_to(PV_PHASE_MIDDLE)) begin_here();
            break;
        case input::StrokeEvent::kResume:
            // Start again from where the controller is now: nothing is painted across the gap.
            break;
        case input::StrokeEvent::kEnd:
            if (state.stroke_open && state.straight) {
                // The line, from the press to here, whatever the path between.
                if (can_paint && glm::length(tip.position - state.line_start) > 1e-6f) {
                    PaintSegment line;
                    line.layer = context.layer->id;
                    line.brush = brush;
                    line.p0 = state.line_start;
                    line.p1 = tip.position;
                    line.orientation = state.line_orientation;
                    line.weight = stroke_weight(settings.weight, 1.0f);
                    line.phase = PV_PHASE_END;
                    const float length = glm::length(line.p1 - line.p0);
                    const std::vector<PaintSegment> pieces =
                        split_segment(line, state.line_orientation,
                                      std::max(max_length, length / float(kMaxLinePieces)), kMaxLinePieces);
                    out.commands.insert(out.commands.end(), pieces.begin(), pieces.end());
                }
                state.stroke_open = state.straight = false;
                break;
            }
            // Nothing across a gap (released as tracking came back) or a jump.
            if (state.stroke_open && follows && glm::length(tip.position - state.last_tip) > 1e-6f)
                segment_to(PV_PHASE_END);
            state.stroke_open = false;
            break;
        case input::StrokeEvent::kIdle:
        case input::StrokeEvent::kPause:
        case input::StrokeEvent::kPaused:
            break;
    }
    state.last_tip_tracked = hand_tracked(hand);
    if (state.last_tip_tracked) {
        state.last_tip = tip.position;
        state.last_tip_stage = tip_stage.position;
        state.last_orientation = tip.orientation;
    }
    state.last_time_ns = input.time_ns;

    // --- Grabs: of the world (navigation.h) or of the selected layer.
    std::array<bool, input::kHandCount> gripping{};
    for (int h = 0; h < input::kHandCount; ++h)
        gripping[h] = input.focused && input.hands[h].grip_click && input.hands[h].grip_valid;
    const int now_count = int(gripping[0]) + int(gripping[1]);
    const int one = gripping[0] ? 0 : 1;  // the gripping hand, when only one grips
    // A gripping hand that jumped since the previous frame restarts the grab at its new pose, as
    // does a change of what the grips move.
    bool jumped = false;
    for (int h = 0; h < input::kHandCount; ++h)
        if (gripping[h] && state.gripping[h] &&
            !plausible_motion(state.last_grip[h].position, input.hands[h].grip.position, dt_ns))
            jumped = true;
    bool restart = gripping != state.gripping || jumped || settings.grab != state.grab_target;
    if (now_count > 0 && !restart && settings.grab == GrabTarget::kWorld) {
        const Navigation moved =
            now_count == 2 ? grab_world(state.grab_navigation, state.grab_hand[0].position,
                                        state.grab_hand[1].position, input.hands[0].grip.position,
                                        input.hands[1].grip.position, settings.free_turn, kMinGrabSpan)
                           : drag_world(state.grab_navigation, state.grab_hand[one].position,
                                        input.hands[one].grip.position);
        if (usable(moved))
            state.navigation = moved;
        else
            restart = true;
    }
    if (context.layer && now_count > 0 && !restart && settings.grab == GrabTarget::kLayer) {
        // The hands taken into the world (the navigation does not change during a layer grab).
        const auto world = [&](const input::Pose& p) { return world_from_stage(state.navigation, p); };
        const Layer moved =
            now_count == 2
                ? follow_two_hands(state.grab_layer, world(state.grab_hand[0]), world(state.grab_hand[1]),
                                   world(input.hands[0].grip), world(input.hands[1].grip))
                : follow_one_hand(state.grab_layer, world(state.grab_hand[one]),
                                  world(input.hands[one].grip));
        if (usable_transform(moved))
            out.commands.push_back(
                TransformLayer{moved.id, moved.position, moved.orientation, moved.voxel_size});
        else
            restart = true;
    }
    if (now_count > 0 && restart) {
        // (Re)start the grab from the world and the layer as they are now, so adding or releasing
        // a hand (or a jump) never moves them.
        if (context.layer) state.grab_layer = *context.layer;
        state.grab_navigation = state.navigation;
        state.grab_target = settings.grab;
        for (int h = 0; h < input::kHandCount; ++h) state.grab_hand[h] = input.hands[h].grip;
    }
    state.gripping = gripping;
    for (int h = 0; h < input::kHandCount; ++h)
        if (input.hands[h].grip_valid) state.last_grip[h] = input.hands[h].grip;
    out.state = state;
    return out;
}

}  // namespace pv::interchange
