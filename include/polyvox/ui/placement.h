// placement.h — where the menu panel is in the world each frame (design document 4.4).
//
// Panel frame: x right, y up, +z out of the panel's face towards the artist; the panel spans
// [-width/2, width/2] x [-height/2, height/2] at z = 0. Pixel (0, 0) of the panel's texture is the
// top-left corner (ImGui's convention). T_world_panel maps panel metres into the world.
//
// Position lock (the default): the panel keeps its offset from the head's *position*, in the
// yaw-only frame the head had when the panel was placed, so the artist can look away from it.
// Rotation lock: the offset is in the head's own frame, so the panel stays in view. Either way the
// panel faces the head. Move mode: the panel follows the hand until end_move() fixes the new offset.
#pragma once

#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/input/input_frame.h"
#include "polyvox/ui/settings.h"

namespace pv::ui {

inline constexpr float kPanelWidth = 0.32f;                     // metres at scale 1
inline constexpr int kPanelPixelsX = 512, kPanelPixelsY = 640;  // the panel texture

struct PanelPose {
    glm::vec3 centre{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};                            // panel axes -> world
    glm::vec2 size{kPanelWidth, kPanelWidth* kPanelPixelsY / kPanelPixelsX};  // metres
    glm::mat4 world_from_panel() const;  // scaled: maps [-0.5, 0.5]^2 onto the panel
};

// The yaw (radians, about +y) of an orientation's forward (-z) direction; 0 looking down -z.
float yaw_of(const glm::quat& orientation);

class Placement {
public:
    explicit Placement(const PanelSettings& settings = {});

    // The pose for this frame's head. The first call after construction, a settings change of the
    // lock, or end_move() takes the head's yaw as the new reference.
    PanelPose update(const input::Pose& head);

    // Adopts new settings (the lock, distance, scale or direction changed). Switching to position
    // lock re-takes the reference yaw at the next update, so the panel stays where the head sees it.
    void set_settings(const PanelSettings& settings);
    const PanelSettings& settings() const { return settings_; }

    // Move mode: while moving, the panel's centre follows `hand` (a pose a short way along its aim),
    // facing the head.
    void begin_move();
    bool moving() const { return moving_; }
    void update_move(const input::Pose& hand);
    // Fixes the offset from the head to where the panel is now (direction and clamped distance go
    // into settings(), for the caller to save).
    void end_move(const input::Pose& head);
    void cancel_move() { moving_ = false; }

    const PanelPose& pose() const { return pose_; }

private:
    glm::quat reference(const input::Pose& head) const;  // the frame the offset is in
    PanelPose facing(glm::vec3 centre, glm::vec3 head) const;

    PanelSettings settings_;
    bool have_yaw_ = false;
    float yaw_ = 0.0f;
    bool moving_ = false;
    glm::vec3 move_centre_{0.0f};
    PanelPose pose_;
};

// Where a ray (origin, unit direction) meets the panel's face: the texture pixel (x right, y down
// from the top-left) and the distance along the ray; nullopt when it misses the panel's rectangle,
// points away, or starts behind it.
struct PanelHit {
    glm::vec2 pixel{0.0f};
    float distance = 0.0f;
};
std::optional<PanelHit> intersect_panel(const PanelPose& panel, glm::vec3 origin, glm::vec3 direction,
                                        glm::ivec2 pixels = {kPanelPixelsX, kPanelPixelsY});

// The laser from a hand's aim pose: along the aim's -z (OpenXR's pointing ray).
std::optional<PanelHit> laser_hit(const PanelPose& panel, const input::Pose& aim,
                                  glm::ivec2 pixels = {kPanelPixelsX, kPanelPixelsY});

// The pointer the ImGui layer feeds to the panel: the laser's hit (or, in desktop mode, the mouse)
// in panel pixels, and its button (the trigger, or the left mouse button).
struct PointerInput {
    bool hovering = false;  // over the panel: the trigger belongs to the menu, not to painting
    glm::vec2 pixel{0.0f};  // x right, y down from the top-left
    bool down = false;
    float wheel = 0.0f;  // scroll steps, + up
};

// The laser pointer of one hand: its aim ray against the panel, the trigger as the button.
PointerInput laser_pointer(const PanelPose& panel, const input::HandInput& hand, bool trigger_pressed,
                           glm::ivec2 pixels = {kPanelPixelsX, kPanelPixelsY});

}  // namespace pv::ui
