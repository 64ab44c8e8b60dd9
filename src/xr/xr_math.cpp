#include "polyvox/xr/xr_math.h"

#include <cmath>

namespace pv::xr {

glm::quat to_glm(const XrQuaternionf& q) { return glm::quat(q.w, q.x, q.y, q.z); }
glm::vec3 to_glm(const XrVector3f& v) { return {v.x, v.y, v.z}; }

XrPosef to_xr(const input::Pose& pose) {
    XrPosef p{};
    p.orientation = {pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w};
    p.position = {pose.position.x, pose.position.y, pose.position.z};
    return p;
}

input::Pose to_world(const glm::mat4& T_world_space, const XrPosef& T_space_x) {
    // Runtimes return unit quaternions up to float error; an all-zero one (untracked) stays identity.
    glm::quat q = to_glm(T_space_x.orientation);
    const float len = glm::length(q);
    q = len > 1e-6f ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const glm::quat q_world_space = glm::normalize(glm::quat_cast(glm::mat3(T_world_space)));
    input::Pose out;
    out.position = glm::vec3(T_world_space * glm::vec4(to_glm(T_space_x.position), 1.0f));
    out.orientation = glm::normalize(q_world_space * q);
    return out;
}

glm::mat4 world_from_space(bool is_stage, float floor_offset) {
    glm::mat4 m(1.0f);
    if (!is_stage) m[3].y = floor_offset;
    return m;
}

glm::mat4 projection_from_fov(const XrFovf& fov, float near, float far) {
    const float l = std::tan(fov.angleLeft), r = std::tan(fov.angleRight);
    const float d = std::tan(fov.angleDown), u = std::tan(fov.angleUp);
    const float w = r - l, h = u - d;
    glm::mat4 p(0.0f);  // column-major: p[column][row]
    p[0][0] = 2.0f / w;
    p[1][1] = 2.0f / h;
    p[2][0] = (r + l) / w;
    p[2][1] = (u + d) / h;
    p[2][3] = -1.0f;
    if (far <= near) {
        p[2][2] = -1.0f;
        p[3][2] = -2.0f * near;
    } else {
        p[2][2] = -(far + near) / (far - near);
        p[3][2] = -2.0f * far * near / (far - near);
    }
    return p;
}

bool pose_valid(XrSpaceLocationFlags flags) {
    const XrSpaceLocationFlags need =
        XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT;
    return (flags & need) == need;
}

}  // namespace pv::xr
