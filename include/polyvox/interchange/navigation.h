// navigation.h — where the painting is in the artist's room: the world as a whole moved, turned
// and scaled by the grips (issue 18). A session setting, never part of the painting: scene files,
// undo and the layers' own transforms do not see it.
//
// Tracking ("stage") space is the runtime's: metres of the real room, y up. The navigation is a
// similarity that places the world in it, with the same conventions as a layer's placement:
//     p_stage = position + orientation * (scale * p_world)
// A scale of 2 shows the world twice its size: a tip of 2 cm at the hand paints 1 cm in the
// world, so a small brush on a scaled-up world paints fine detail.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/input/input_frame.h"

namespace pv::interchange {

inline constexpr float kMinWorldScale = 0.01f;
inline constexpr float kMaxWorldScale = 100.0f;

struct Navigation {
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float scale = 1.0f;
};

glm::vec3 stage_from_world(const Navigation& n, glm::vec3 p);
glm::vec3 world_from_stage(const Navigation& n, glm::vec3 p);
glm::quat stage_from_world(const Navigation& n, glm::quat q);
glm::quat world_from_stage(const Navigation& n, glm::quat q);
input::Pose world_from_stage(const Navigation& n, const input::Pose& pose);

// One grip drags the world with the hand: translation only. Turning the world with one hand
// follows every twist of the wrist, which is hard to control and makes people ill; two hands turn.
Navigation drag_world(const Navigation& start, glm::vec3 hand_before, glm::vec3 hand_now);

// Two grips: the world follows the hands' midpoint, scales by the change in their distance
// (clamped to kMinWorldScale..kMaxWorldScale, the midpoint staying put) and turns as the line
// between them turned: about the vertical only (what is up stays up), or freely. Hands nearer than
// `min_span` at the start or now only move it (no ratio or direction from a tiny distance).
Navigation grab_world(const Navigation& start, glm::vec3 left_before, glm::vec3 right_before,
                      glm::vec3 left_now, glm::vec3 right_now, bool free_turn, float min_span);

bool usable(const Navigation& n);

}  // namespace pv::interchange
