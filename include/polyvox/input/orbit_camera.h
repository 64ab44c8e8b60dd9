// orbit_camera.h — the desktop painting camera, as Blender and Substance 3D Modeler move theirs:
// it circles a target point (orbit), slides with it (pan), moves towards the point under the
// cursor (zoom) and frames a box (F). It only moves the eye: the painting never moves.
//
// Conventions (the world's: right-handed, y up, -z forward): yaw turns about +y, 0 looks along
// -z; pitch tilts about the camera's x axis, positive looks up, kept inside +-89 degrees so the
// view never flips. The eye sits `distance` behind the target along the view direction.
#pragma once

#include <glm/glm.hpp>

#include "polyvox/input/input_frame.h"

namespace pv::input {

struct CameraRay {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

class OrbitCamera {
public:
    static constexpr float kFovY = 0.8f;             // radians (46 degrees), vertical
    static constexpr float kNear = 0.01f;            // metres
    static constexpr float kOrbitPerPixel = 0.006f;  // radians per pixel of drag
    static constexpr float kZoomPerStep = 0.85f;     // distance factor per wheel step in
    static constexpr float kMinDistance = 0.02f;     // metres
    static constexpr float kMaxDistance = 500.0f;    // metres
    static constexpr float kMaxPitch = 1.553f;       // 89 degrees
    static constexpr float kFrameMargin = 1.15f;     // F leaves this much room around the box

    OrbitCamera();

    glm::vec3 target() const { return target_; }
    float distance() const { return distance_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    glm::vec3 eye() const;
    glm::vec3 forward() const;  // unit, from the eye towards the target
    glm::vec3 right() const;
    glm::vec3 up() const;
    // T_world_camera: the head pose an InputFrame carries (the camera looks along its -z).
    Pose pose() const;
    glm::mat4 view() const;                    // T_camera_world
    glm::mat4 projection(float aspect) const;  // GL clip from camera, far plane from distance
    float far_plane() const;

    void set(glm::vec3 target, float distance, float yaw, float pitch);
    // Drag by (dx, dy) pixels: right turns the view to the left of the painting (the painting
    // seems to turn with the mouse), down tilts it to look from above.
    void orbit(float dx_pixels, float dy_pixels);
    // Drag by (dx, dy) pixels in a viewport `height` pixels high: the point at the target's
    // depth follows the cursor exactly.
    void pan(float dx_pixels, float dy_pixels, float viewport_height);
    // `steps` wheel clicks (positive: in) towards the point under the cursor at the target's
    // depth, so that point stays under the cursor. `cursor` is in pixels, top-left origin.
    void zoom(float steps, glm::vec2 cursor, glm::vec2 viewport);
    // Looks at the box's centre from the current direction, far enough that the box's bounding
    // sphere fits the narrower field of view with kFrameMargin.
    void frame(glm::vec3 box_min, glm::vec3 box_max, float aspect);

    // The ray through pixel `cursor` (top-left origin, pixel centres at +0.5).
    CameraRay ray(glm::vec2 cursor, glm::vec2 viewport) const;

private:
    glm::vec3 target_{0.0f};
    float distance_ = 1.0f;
    float yaw_ = 0.0f, pitch_ = 0.0f;
};

}  // namespace pv::input
