// desktop_simulator.h — the headset and controllers simulated with mouse and keyboard, producing the
// same InputFrame as OpenXR. The camera is the head; the right controller floats in front of it
// and follows it, the left one beside it.
//
//   W A S D      move (on the floor plane)      Q / E          down / up
//   right drag   look around                   left button    trigger (right hand)
//   arrow keys   touch the trackpad there      Space          trackpad click
//   G            grip                          M              menu
//
// The logic takes plain control states, so tests drive it without a window; read_glfw_controls
// fills them from a GLFW window.
#pragma once

#include "polyvox/input/input_frame.h"

struct GLFWwindow;

namespace pv::input {

struct DesktopControls {
    bool forward = false, back = false, left = false, right = false, down = false, up = false;
    bool look = false;  // right mouse button held
    double cursor_x = 0.0, cursor_y = 0.0;
    bool trigger = false;  // left mouse button
    bool pad_up = false, pad_down = false, pad_left = false, pad_right = false, pad_click = false;
    bool grip = false, menu = false;
};

DesktopControls read_glfw_controls(GLFWwindow* window);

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
