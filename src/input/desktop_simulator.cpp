#include "polyvox/input/desktop_simulator.h"

#include <algorithm>
#include <cmath>

namespace pv::input {

DesktopSimulator::DesktopSimulator() = default;

InputFrame DesktopSimulator::update(const DesktopControls& c, double dt) {
    if (c.look && looking_) {
        yaw_ -= static_cast<float>(c.cursor_x - last_x_) * kLookPerPixel;
        pitch_ -= static_cast<float>(c.cursor_y - last_y_) * kLookPerPixel;
        pitch_ = std::clamp(pitch_, -1.5f, 1.5f);
    }
    looking_ = c.look;
    last_x_ = c.cursor_x;
    last_y_ = c.cursor_y;

    const glm::quat q_yaw = glm::angleAxis(yaw_, glm::vec3(0, 1, 0));
    const glm::quat q_head = q_yaw * glm::angleAxis(pitch_, glm::vec3(1, 0, 0));
    const glm::vec3 forward = q_yaw * glm::vec3(0, 0, -1), right = q_yaw * glm::vec3(1, 0, 0);
    // Per axis, the seconds moved that way this frame: held times when the window knows them (a
    // tap moves by how long it was down), else the frame's length for each key down.
    const double along = c.held_known ? c.forward_s - c.back_s : dt * double(int(c.forward) - int(c.back));
    const double across = c.held_known ? c.right_s - c.left_s : dt * double(int(c.right) - int(c.left));
    const double vertical = c.held_known ? c.up_s - c.down_s : dt * double(int(c.up) - int(c.down));
    glm::vec3 move = forward * float(along) + right * float(across);
    move.y += float(vertical);
    // Diagonals no faster than one key: the longest axis sets how far.
    const double longest = std::max({std::abs(along), std::abs(across), std::abs(vertical)});
    if (glm::dot(move, move) > 0.0f) position_ += glm::normalize(move) * kSpeed * static_cast<float>(longest);
    position_.y = std::max(position_.y, 0.1f);
    time_ += dt;

    InputFrame f;
    f.frame = frame_++;
    f.time_ns = static_cast<int64_t>(time_ * 1e9);
    f.source = InputSource::kDesktop;
    f.focused = true;
    f.head_valid = true;
    f.head = {position_, q_head};
    const glm::mat4 T_world_head = to_matrix(f.head);
    const glm::vec3 offsets[kHandCount] = {{-0.25f, -0.3f, -0.35f}, {0.2f, -0.2f, -0.45f}};
    for (int h = 0; h < kHandCount; ++h) {
        HandInput& hand = f.hands[h];
        hand.grip_valid = hand.aim_valid = hand.active = true;
        hand.grip = {glm::vec3(T_world_head * glm::vec4(offsets[h], 1.0f)), q_head};
        hand.aim = hand.grip;
    }
    HandInput& r = f.hand(Hand::kRight);
    r.trigger = c.trigger ? 1.0f : 0.0f;
    r.trackpad = {float(c.pad_right - c.pad_left), float(c.pad_up - c.pad_down)};
    if (glm::dot(r.trackpad, r.trackpad) > 1.0f) r.trackpad = glm::normalize(r.trackpad);
    r.trackpad_touch = c.pad_up || c.pad_down || c.pad_left || c.pad_right || c.pad_click;
    r.trackpad_click = c.pad_click;
    r.grip_click = c.grip;
    r.menu_click = c.menu;
    return f;
}

}  // namespace pv::input
