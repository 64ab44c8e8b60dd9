// xr_math.h — OpenXR poses and fields of view in the engine's conventions (docs/xr.md).
//
// OpenXR and the engine agree on handedness and units: right-handed, +y up, -z forward, metres.
// What differs: quaternion component order (XrQuaternionf is x, y, z, w; glm::quat is built as
// w, x, y, z), and the origin. The app's OpenXR space (STAGE, or LOCAL when STAGE is missing) maps
// into the world through T_world_space, which for LOCAL lifts the origin by the floor offset so that
// the floor is at world y = 0 either way.
#pragma once

#include <openxr/openxr.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/input/input_frame.h"

namespace pv::xr {

glm::quat to_glm(const XrQuaternionf& q);
glm::vec3 to_glm(const XrVector3f& v);
XrPosef to_xr(const input::Pose& pose);

// T_world_x from the space-relative XrPosef T_space_x.
input::Pose to_world(const glm::mat4& T_world_space, const XrPosef& T_space_x);

// T_world_space for the reference space the session got: identity for STAGE; for LOCAL (origin at
// the head's starting position) a lift of `floor_offset` metres so the floor lands at y = 0.
glm::mat4 world_from_space(bool is_stage, float floor_offset);

// GL clip-from-eye for an OpenXR field of view (angles in radians, left and down negative), depth
// -1..1 as glm::perspective makes; far <= near means an infinite far plane.
glm::mat4 projection_from_fov(const XrFovf& fov, float near, float far);

// A pose is usable when both its orientation and its position are valid.
bool pose_valid(XrSpaceLocationFlags flags);

}  // namespace pv::xr
