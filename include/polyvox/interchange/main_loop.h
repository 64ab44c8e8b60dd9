// main_loop.h — one frame of the Interchange (design 4.5.2): input in, the pure control
// function, the commands run on the engine (the memory flag loop inside), a report out. The
// caller then renders (the frame's painting is already in the Voxel State, so a segment is
// visible in the frame of its input) and submits.
#pragma once

#include <string>
#include <vector>

#include "polyvox/interchange/controls.h"
#include "polyvox/interchange/engine.h"

namespace pv::interchange {

struct FrameReport {
    size_t commands = 0;
    size_t segments = 0;                // applied, mirrored ones counted twice
    bool stroke_began = false;          // for a haptic pulse
    bool tick = false;                  // a controller shortcut (undo, redo) fired: a short haptic tick
    std::vector<std::string> warnings;  // for the artist: toasts
    std::vector<std::string> errors;    // commands refused, with the reason
    bool damaged = false;               // a command left the painting possibly damaged (engine.h)
    bool autosaved = false;             // the session wrote its recovery file after this frame
    std::string autosave_error;         // or tried to and could not (why); also a toast
    double engine_ms = 0.0;
};

class MainLoop {
public:
    explicit MainLoop(Engine& engine, ControlSettings settings = {});

    // Runs the controls on this frame's input, then every command they (and `extra`, e.g. the
    // menu's actions) produced, in order.
    FrameReport step(const input::InputFrame& input, const std::vector<Command>& extra = {},
                     MenuFocus menu = {});

    // Where each hand's brush tip is now (for the preview), in stage space, when tracked.
    std::optional<input::Pose> tip(input::Hand hand) const;
    // Where the world is in the room (navigation.h); reset_view puts it back where it started.
    const Navigation& navigation() const { return state_.navigation; }
    void reset_view() { state_.navigation = {}, state_.grab_navigation = {}; }
    const ControlSettings& settings() const { return settings_; }
    // Whether the painting hand is in a stroke (its trigger held), whatever the Engine has seen.
    bool stroke_open() const { return state_.stroke_open; }
    void set_settings(const ControlSettings& s) { settings_ = s; }
    Engine& engine() { return engine_; }

private:
    ControlStep step_controls(const input::InputFrame& input, const ControlContext& context);

    Engine& engine_;
    ControlSettings settings_;
    ControlState state_;
    input::InputFrame last_input_;
};

}  // namespace pv::interchange
