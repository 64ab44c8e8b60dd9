#include "polyvox/input/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pv::input {

OrbitCamera::OrbitCamera() = default;

void OrbitCamera::set(glm::vec3 target, float distance, float yaw, float pitch) {
    target_ = target;
    distance_ = std::clamp(distance, kMinDistance, kMaxDistance);
    yaw_ = yaw;
    pitch_ = std::clamp(pitch, -kMaxPitch, kMaxPitch);
}

glm::vec3 OrbitCamera::forward() const {
    // yaw 0, pitch 0 looks along -z; yaw turns about +y (counter-clockwise seen from above).
    return {-std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), -std::cos(yaw_) * std::cos(pitch_)};
}

glm::vec3 OrbitCamera::right() const { return {std::cos(yaw_), 0.0f, -std::sin(yaw_)}; }

glm::vec3 OrbitCamera::up() const { return glm::cross(right(), forward()); }

glm::vec3 OrbitCamera::eye() const { return target_ - distance_ * forward(); }

Pose OrbitCamera::pose() const {
    // Columns: camera x = right, y = up, z = -forward.
    const glm::mat3 basis(right(), up(), -forward());
    return {eye(), glm::normalize(glm::quat_cast(basis))};
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target_, up()); }

float OrbitCamera::far_plane() const { return std::max(100.0f, 50.0f * distance_); }

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(kFovY, aspect, kNear, far_plane());
}

void OrbitCamera::orbit(float dx, float dy) {
    set(target_, distance_, yaw_ - dx * kOrbitPerPixel, pitch_ - dy * kOrbitPerPixel);
}

void OrbitCamera::pan(float dx, float dy, float viewport_height) {
    if (viewport_height <= 0.0f) return;
    // Metres per pixel at the target's depth.
    const float per_pixel = 2.0f * distance_ * std::tan(0.5f * kFovY) / viewport_height;
    target_ += per_pixel * (-dx * right() + dy * up());
}

void OrbitCamera::zoom(float steps, glm::vec2 cursor, glm::vec2 viewport) {
    const float old_distance = distance_;
    const float new_distance =
        std::clamp(old_distance * std::pow(kZoomPerStep, steps), kMinDistance, kMaxDistance);
    if (viewport.x <= 0.0f || viewport.y <= 0.0f) {
        distance_ = new_distance;
        return;
    }
    // The point under the cursor on the plane through the target facing the camera; moving the
    // target towards it by the same share as the distance keeps it under the cursor.
    const CameraRay r = ray(cursor, viewport);
    const float along = glm::dot(r.direction, forward());
    const glm::vec3 under = along > 1e-6f ? r.origin + r.direction * (old_distance / along) : target_;
    const float share = 1.0f - new_distance / old_distance;
    target_ += share * (under - target_);
    distance_ = new_distance;
}

void OrbitCamera::frame(glm::vec3 box_min, glm::vec3 box_max, float aspect) {
    const glm::vec3 centre = 0.5f * (box_min + box_max);
    const float radius = std::max(0.5f * glm::length(box_max - box_min), 0.01f);
    const float half_fov = 0.5f * std::min(kFovY, 2.0f * std::atan(std::tan(0.5f * kFovY) * aspect));
    set(centre, kFrameMargin * radius / std::sin(half_fov), yaw_, pitch_);
}

CameraRay OrbitCamera::ray(glm::vec2 cursor, glm::vec2 viewport) const {
    const float aspect = viewport.y > 0.0f ? viewport.x / viewport.y : 1.0f;
    const float ndc_x = 2.0f * cursor.x / std::max(viewport.x, 1.0f) - 1.0f;
    const float ndc_y = 1.0f - 2.0f * cursor.y / std::max(viewport.y, 1.0f);
    const float t = std::tan(0.5f * kFovY);
    const glm::vec3 d = forward() + ndc_x * t * aspect * right() + ndc_y * t * up();
    return {eye(), glm::normalize(d)};
}

}  // namespace pv::input
