#include "polyvox/interchange/controls.h"

#include <algorithm>
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

namespace pv::interchange {
namespace {

bool hand_tracked(const input::HandInput& hand) { return hand.aim_valid || hand.grip_valid; }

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
    if (d0 < 1e-4f || d1 < 1e-4f) return start;
    const float scale = d1 / d0;
    const glm::quat turn = glm::rotation(v0 / d0, v1 / d1);
    const glm::vec3 m0 = 0.5f * (l0.position + r0.position), m1 = 0.5f * (l1.position + r1.position);
    Layer l = start;
    l.position = m1 + turn * (scale * (start.position - m0));
    l.orientation = glm::normalize(turn * start.orientation);
    l.voxel_size = start.voxel_size * scale;
    return l;
}

}  // namespace

input::Pose tip_pose(const input::HandInput& hand, float tip_offset) {
    const input::Pose& base = hand.aim_valid ? hand.aim : hand.grip;
    input::Pose tip = base;
    tip.position = base.position + base.orientation * glm::vec3(0.0f, 0.0f, -tip_offset);
    return tip;
}

std::vector<PaintSegment> split_segment(const PaintSegment& segment, glm::quat from, float max_length) {
    const float length = glm::length(segment.p1 - segment.p0);
    const int pieces = max_length > 0.0f ? std::max(1, static_cast<int>(std::ceil(length / max_length))) : 1;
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

ControlStep step(ControlState state, const input::InputFrame& input, const ControlContext& context) {
    ControlStep out;
    const ControlSettings& settings = context.settings;

    // --- Strokes, with the painting hand (whose trigger the menu may hold this frame).
    input::HandInput hand = input.hand(settings.painting_hand);
    if (context.menu.pointer_on_panel || context.menu.panel_moving) hand.trigger = 0.0f;
    input::HandMapping& mapping = state.hands[static_cast<int>(settings.painting_hand)];
    const input::StrokeEvent event = mapping.update(hand, input.focused);
    const input::Pose tip = tip_pose(hand, settings.tip_offset);
    const float trigger = std::clamp(hand.trigger, 0.0f, 1.0f);
    const float weight = stroke_weight(settings.weight, trigger);
    const float smallest = std::min({context.brush.extent.x, context.brush.extent.y, context.brush.extent.z});
    const float max_length = settings.max_segment_share * smallest;

    const auto segment_to = [&](uint32_t phase) {
        PaintSegment s;
        s.layer = context.layer->id;
        s.brush = context.brush;
        s.p0 = state.last_tip;
        s.p1 = tip.position;
        s.orientation = tip.orientation;
        s.weight = weight;
        const double dt = double(input.time_ns - state.last_time_ns) * 1e-9;
        s.speed = dt > 0.0 ? float(glm::length(s.p1 - s.p0) / dt) : 0.0f;
        s.phase = phase;
        for (PaintSegment& piece : split_segment(s, state.last_orientation, max_length))
            out.commands.push_back(piece);
    };

    const bool can_paint = context.layer.has_value() && hand_tracked(hand);
    switch (event) {
        case input::StrokeEvent::kBegin:
            if (!can_paint) break;
            state.stroke_open = true;
            state.last_tip = tip.position;
            state.last_orientation = tip.orientation;
            segment_to(PV_PHASE_BEGIN);  // a dab where the stroke starts
            out.stroke_began = true;
            break;
        case input::StrokeEvent::kContinue:
            if (!state.stroke_open || !can_paint) break;
            segment_to(PV_PHASE_MIDDLE);
            break;
        case input::StrokeEvent::kResume:
            // Start again from where the controller is now: nothing is painted across the gap.
            break;
        case input::StrokeEvent::kEnd:
            if (state.stroke_open && can_paint && glm::length(tip.position - state.last_tip) > 1e-6f)
                segment_to(PV_PHASE_END);
            state.stroke_open = false;
            break;
        case input::StrokeEvent::kIdle:
        case input::StrokeEvent::kPause:
        case input::StrokeEvent::kPaused:
            break;
    }
    if (hand_tracked(hand)) {
        state.last_tip = tip.position;
        state.last_orientation = tip.orientation;
    }
    state.last_time_ns = input.time_ns;

    // --- Grabs of the selected layer.
    std::array<bool, input::kHandCount> gripping{};
    for (int h = 0; h < input::kHandCount; ++h)
        gripping[h] = input.focused && input.hands[h].grip_click && input.hands[h].grip_valid;
    const int now_count = int(gripping[0]) + int(gripping[1]);
    const bool changed = gripping != state.gripping;
    if (context.layer && now_count > 0) {
        if (changed) {
            // (Re)start the grab from the layer as it is now, so adding or releasing a hand never jumps.
            state.grab_layer = *context.layer;
            for (int h = 0; h < input::kHandCount; ++h) state.grab_hand[h] = input.hands[h].grip;
        } else {
            const Layer moved =
                now_count == 2 ? follow_two_hands(state.grab_layer, state.grab_hand[0], state.grab_hand[1],
                                                  input.hands[0].grip, input.hands[1].grip)
                               : follow_one_hand(state.grab_layer, state.grab_hand[gripping[0] ? 0 : 1],
                                                 input.hands[gripping[0] ? 0 : 1].grip);
            out.commands.push_back(
                TransformLayer{moved.id, moved.position, moved.orientation, moved.voxel_size});
        }
    }
    state.gripping = gripping;
    out.state = state;
    return out;
}

}  // namespace pv::interchange
