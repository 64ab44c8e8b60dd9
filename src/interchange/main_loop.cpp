#include "polyvox/interchange/main_loop.h"

#include <chrono>

namespace pv::interchange {

MainLoop::MainLoop(Engine& engine, ControlSettings settings) : engine_(engine), settings_(settings) {}

FrameReport MainLoop::step(const input::InputFrame& input, const std::vector<Command>& extra,
                           MenuFocus menu) {
    FrameReport report;
    const auto start = std::chrono::steady_clock::now();
    ControlContext context;
    context.brush = engine_.brush();
    context.settings = settings_;
    context.menu = menu;
    if (const auto id = engine_.selected())
        if (const Layer* l = engine_.layer(*id)) context.layer = *l;
    const bool stroke_was_open = state_.stroke_open;
    ControlStep s = step_controls(input, context);
    report.stroke_began = s.stroke_began;
    std::vector<Command> commands = extra;
    commands.insert(commands.end(), s.commands.begin(), s.commands.end());
    for (const Command& c : commands) {
        const CommandResult r = engine_.run(c);
        ++report.commands;
        report.segments += r.segments_applied;
        report.warnings.insert(report.warnings.end(), r.warnings.begin(), r.warnings.end());
        if (!r.ok) report.errors.push_back(r.damaged ? r.error : describe(c) + ": " + r.error);
        report.damaged = report.damaged || r.damaged;
    }
    // A release with the brush standing still ends the stroke without a last segment: close it in
    // the Engine too (its undo entry, the warning for a stroke that changed nothing).
    if (stroke_was_open && !state_.stroke_open)
        if (const auto w = engine_.end_stroke()) report.warnings.push_back(*w);
    report.engine_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    last_input_ = input;
    return report;
}

ControlStep MainLoop::step_controls(const input::InputFrame& input, const ControlContext& context) {
    ControlStep s = interchange::step(state_, input, context);
    state_ = s.state;
    return s;
}

std::optional<input::Pose> MainLoop::tip(input::Hand hand) const {
    const input::HandInput& h = last_input_.hand(hand);
    if (!h.aim_valid && !h.grip_valid) return std::nullopt;
    // The preview is drawn where a stroke would paint: not at a pose the controls refuse.
    const input::Pose tip = tip_pose(h, settings_.tip_offset);
    if (!usable_pose(tip)) return std::nullopt;
    return tip;
}

}  // namespace pv::interchange
