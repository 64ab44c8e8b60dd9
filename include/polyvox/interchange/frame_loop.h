// frame_loop.h — the one frame loop every mode runs (XR, the desktop window, replay), split the
// way the OpenXR SDK's hello_xr splits a frame:
//
//     begin_frame()  -> this frame's input, and whether a picture is wanted
//     tick           -> the painting session: menu, controls, commands on the Engine (every frame,
//                       rendered or not, so a frame the runtime does not want drawn still paints)
//     render         -> for each eye: the presenter binds its target, the session draws into it
//     end_frame()    -> the presenter submits, swaps or logs
//
// Sources and presenters are small adapters in app/ (OpenXR, GLFW window, timeline + offscreen
// target); the sequence itself is written once, here.
#pragma once

#include <cstddef>
#include <optional>

#include "polyvox/gl/eye_view.h"
#include "polyvox/input/input_frame.h"
#include "polyvox/interchange/main_loop.h"
#include "polyvox/render/view.h"

namespace pv::interchange {

class PaintingSession;

struct FrameStart {
    input::InputFrame input;
    float dt_s = 0.0f;       // since the previous frame (the autosave timer, the menu's animations)
    bool render = true;      // false: no picture this frame (OpenXR shouldRender unset, views
                             // untracked, a minimised window); the tick still runs
    float min_near = 0.05f;  // the nearest the source's near plane may be (metres)
    // Set by run_frames after the tick, from the scene seen from the head: the planes every eye's
    // projection uses this frame, so a painting of any size is drawn whole.
    render::ClipPlanes clip;
};

// Where frames come from.
class FrameSource {
public:
    virtual ~FrameSource() = default;
    // Waits for the next frame (OpenXR: xrWaitFrame and xrBeginFrame); nullopt when the source
    // has ended (the session is exiting or lost, the window closed, the timeline ran out).
    virtual std::optional<FrameStart> begin_frame() = 0;
};

// Where frames go.
class Presenter {
public:
    virtual ~Presenter() = default;
    virtual int eye_count() const = 0;
    // Binds eye `eye`'s target (framebuffer and viewport) and says how it sees the world.
    virtual gl::EyeView bind_eye(const FrameStart& frame, int eye) = 0;
    // After the eye is drawn (OpenXR: release the swapchain image; the mirror window copies it).
    virtual void finish_eye(const FrameStart& frame, int eye) = 0;
    // After the tick and, when rendered, the eyes: submit, swap, log. Called every frame.
    virtual void end_frame(const FrameStart& frame, const FrameReport& report) = 0;
};

struct FrameLoopTotals {
    size_t frames = 0;
    size_t rendered = 0;
    size_t segments = 0;
};

// Runs frames until the source ends.
FrameLoopTotals run_frames(FrameSource& source, Presenter& presenter, PaintingSession& session);

}  // namespace pv::interchange
