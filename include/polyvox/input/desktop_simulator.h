// desktop_simulator.h — the headset and controllers simulated with mouse and keyboard, producing the
// same InputFrame as OpenXR. The camera is the head; the right controller floats in front of it
// and follows it, the left one beside it.
//
//   W A S D      move (on the floor plane)      Q / E          down / up
//   right drag   look around                   left button    trigger (right hand)
//   arrow keys   touch the trackpad there      Space          trackpad click
//   G            grip                          M              menu
//
// The logic takes plain control states, so tests drive it without a window; `--simulate-xr`
// (src/app/simulate_xr_mode.cpp) fills them from the window's events (input/key_hold.h).
#pragma once

#include "polyvox/input/input_frame.h"

namespace pv::input {

struct DesktopControls {
    bool forward = false, back = false, left = false, right = false, down = false, up = false;
    // Seconds each movement key was held this frame (key_hold.h), when known: then movement is
    // by these, not by the frame's length times the booleans.
    bool held_known = false;
    double forward_s = 0.0, back_s = 0.0, left_s = 0.0, right_s = 0.0, down_s = 0.0, up_s = 0.0;
    bool look = false;  // right mouse button held
    double cursor_x = 0.0, cursor_y = 0.0;
    bool trigger = false;  // left mouse button
    bool pad_up = false, pad_down = false, pad_left = false, pad_right = false, pad_click = false;
    bool grip = false, menu = false;
};

class DesktopSimulator {
public:
    DesktopSimulator();
    // Advances by `dt` seconds with this frame's controls and returns the input it amounts to.
    InputFrame update(const DesktopControls& controls, double dt);

    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    glm::vec3 position() const { return position_; }

    static constexpr float kSpeed = 1.5f;           // metres per second
    static constexpr float kLookPerPixel = 0.004f;  // radians per pixel of mouse drag

private:
    glm::vec3 position_{0.0f, 1.6f, 1.5f};
    float yaw_ = 0.0f, pitch_ = 0.0f;  // radians; yaw about +y, 0 looks along -z
    bool looking_ = false;
    double last_x_ = 0.0, last_y_ = 0.0;
    uint64_t frame_ = 0;
    double time_ = 0.0;
};

}  // namespace pv::input
