#include "polyvox/ui/placement.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace pv::ui {

glm::mat4 PanelPose::world_from_panel() const {
    glm::mat4 m = glm::mat4_cast(orientation);
    m[3] = glm::vec4(centre, 1.0f);
    return glm::scale(m, glm::vec3(size, 1.0f));
}

float yaw_of(const glm::quat& orientation) {
    const glm::vec3 f = orientation * glm::vec3(0.0f, 0.0f, -1.0f);
    if (f.x * f.x + f.z * f.z < 1e-10f) {  // looking straight up or down: use the up vector's heading
        const glm::vec3 u = orientation * glm::vec3(0.0f, 1.0f, 0.0f) * (f.y > 0.0f ? -1.0f : 1.0f);
        return std::atan2(-u.x, -u.z);
    }
    return std::atan2(-f.x, -f.z);
}

Placement::Placement(const PanelSettings& settings) : settings_(settings) {}

void Placement::set_settings(const PanelSettings& settings) {
    if (settings.rotation_lock != settings_.rotation_lock) have_yaw_ = false;
    settings_ = settings;
}

glm::quat Placement::reference(const input::Pose& head) const {
    if (settings_.rotation_lock) return head.orientation;
    return glm::angleAxis(yaw_, glm::vec3(0.0f, 1.0f, 0.0f));
}

PanelPose Placement::facing(glm::vec3 centre, glm::vec3 head) const {
    PanelPose p;
    p.centre = centre;
    p.size =
        glm::vec2(kPanelWidth, kPanelWidth * float(kPanelPixelsY) / float(kPanelPixelsX)) * settings_.scale;
    glm::vec3 z = head - centre;  // the panel's face looks at the head
    if (glm::dot(z, z) < 1e-10f) z = glm::vec3(0.0f, 0.0f, 1.0f);
    z = glm::normalize(z);
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    if (std::fabs(glm::dot(z, up)) > 0.999f) up = glm::vec3(0.0f, 0.0f, -1.0f);
    const glm::vec3 x = glm::normalize(glm::cross(up, z));
    const glm::vec3 y = glm::cross(z, x);
    p.orientation = glm::quat_cast(glm::mat3(x, y, z));
    return p;
}

PanelPose Placement::update(const input::Pose& head) {
    if (!have_yaw_) {
        yaw_ = yaw_of(head.orientation);
        have_yaw_ = true;
    }
    if (moving_) {
        pose_ = facing(move_centre_, head.position);
        return pose_;
    }
    const glm::vec3 centre = head.position + reference(head) * (settings_.direction * settings_.distance);
    pose_ = facing(centre, head.position);
    if (settings_.rotation_lock) {
        // Fixed to the head: facing the eye in the head's frame, so it also rolls with the head.
        pose_.orientation =
            head.orientation * facing(settings_.direction * settings_.distance, glm::vec3(0.0f)).orientation;
    }
    return pose_;
}

void Placement::begin_move() {
    moving_ = true;
    move_centre_ = pose_.centre;
}

void Placement::update_move(const input::Pose& hand) {
    if (moving_) move_centre_ = hand.position + hand.orientation * glm::vec3(0.0f, 0.0f, -0.1f);
}

void Placement::end_move(const input::Pose& head) {
    if (!moving_) return;
    moving_ = false;
    yaw_ = yaw_of(head.orientation);
    have_yaw_ = true;
    const glm::vec3 offset = glm::inverse(reference(head)) * (move_centre_ - head.position);
    const float length = glm::length(offset);
    if (length > 1e-4f) settings_.direction = offset / length;
    settings_.distance = std::clamp(length, kMinPanelDistance, kMaxPanelDistance);
    update(head);
}

std::optional<PanelHit> intersect_panel(const PanelPose& panel, glm::vec3 origin, glm::vec3 direction,
                                        glm::ivec2 pixels) {
    const glm::vec3 n = panel.orientation * glm::vec3(0.0f, 0.0f, 1.0f);
    const float denom = glm::dot(direction, n);
    if (!(denom < -1e-6f)) return std::nullopt;  // parallel, or reaching the panel from behind
    const float t = glm::dot(panel.centre - origin, n) / denom;
    if (!(t >= 0.0f)) return std::nullopt;
    const glm::vec3 local = glm::inverse(panel.orientation) * (origin + t * direction - panel.centre);
    const float u = local.x / panel.size.x + 0.5f, v = 0.5f - local.y / panel.size.y;
    if (u < 0.0f || u > 1.0f || v < 0.0f || v > 1.0f) return std::nullopt;
    return PanelHit{glm::vec2(u * float(pixels.x), v * float(pixels.y)), t};
}

std::optional<PanelHit> laser_hit(const PanelPose& panel, const input::Pose& aim, glm::ivec2 pixels) {
    return intersect_panel(panel, aim.position,
                           glm::normalize(aim.orientation * glm::vec3(0.0f, 0.0f, -1.0f)), pixels);
}

PointerInput laser_pointer(const PanelPose& panel, const input::HandInput& hand, bool trigger_pressed,
                           glm::ivec2 pixels) {
    PointerInput p;
    // The button goes to ImGui even off the panel, so a press that began elsewhere is not a click.
    p.down = trigger_pressed;
    if (!hand.aim_valid) return p;
    if (const std::optional<PanelHit> hit = laser_hit(panel, hand.aim, pixels)) {
        p.hovering = true;
        p.pixel = hit->pixel;
    }
    return p;
}

}  // namespace pv::ui
