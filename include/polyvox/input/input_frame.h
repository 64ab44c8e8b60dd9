// input_frame.h — what the headset and the controllers said this frame, in engine conventions
// (docs/xr.md): the one plain struct the OpenXR layer, the desktop simulator and scripted input all
// produce, and the Interchange reads. No OpenXR or GL types here.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pv::input {

enum class Hand : uint8_t { kLeft = 0, kRight = 1 };
inline constexpr int kHandCount = 2;
inline const char* to_string(Hand hand) { return hand == Hand::kLeft ? "left" : "right"; }

// A rigid transform T_world_x: p_world = position + orientation * p_x. Metres, world frame
// (right-handed, y up, -z forward, floor at y = 0).
struct Pose {
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z): identity
};

// The pose as a matrix: T_world_x.
inline glm::mat4 to_matrix(const Pose& pose) {
    glm::mat4 m = glm::mat4_cast(glm::normalize(pose.orientation));
    m[3] = glm::vec4(pose.position, 1.0f);
    return m;
}

// Where the trackpad (or thumbstick) points, after the dead zone: see input_mapping.h.
enum class PadDirection : uint8_t { kNone, kCentre, kUp, kDown, kLeft, kRight };
const char* to_string(PadDirection direction);

struct HandInput {
    bool grip_valid = false;   // grip pose tracked this frame (position and orientation valid)
    bool aim_valid = false;    // aim pose tracked this frame
    Pose grip;                 // T_world_grip: the palm, OpenXR's grip pose
    Pose aim;                  // T_world_aim: the pointing ray along -z
    float trigger = 0.0f;      // 0..1
    glm::vec2 trackpad{0.0f};  // -1..1, +x right, +y up (a thumbstick on controllers without a pad)
    bool trackpad_click = false;
    bool trackpad_touch = false;
    bool grip_click = false;  // squeeze
    bool menu_click = false;
    bool active = false;  // the runtime reports the controller's actions as active
};

enum class InputSource : uint8_t { kNone, kOpenXr, kDesktop, kScripted };
const char* to_string(InputSource source);

struct InputFrame {
    uint64_t frame = 0;   // frames since the source started
    int64_t time_ns = 0;  // predicted display time (OpenXR) or time since start (others)
    InputSource source = InputSource::kNone;
    bool focused = false;  // input is live (OpenXR: session FOCUSED); false means ignore buttons
    bool head_valid = false;
    Pose head;  // T_world_head: between the eyes
    std::array<HandInput, kHandCount> hands{};

    HandInput& hand(Hand h) { return hands[static_cast<int>(h)]; }
    const HandInput& hand(Hand h) const { return hands[static_cast<int>(h)]; }
};

}  // namespace pv::input
