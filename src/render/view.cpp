#include "polyvox/render/view.h"

#include <algorithm>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

namespace pv::render {

glm::mat4 world_from_svo(const SvoInstance& svo) {
    return glm::translate(glm::mat4(1.0f), svo.position) * glm::mat4_cast(svo.orientation) *
           glm::scale(glm::mat4(1.0f), glm::vec3(svo.voxel_size));
}

View look_at(glm::vec3 eye, glm::vec3 target, float fovy, int width, int height, float near, float far) {
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    // Looking straight up or down: any up that is not parallel to the view axis will do.
    if (glm::length(glm::cross(target - eye, up)) < 1e-6f * glm::length(target - eye))
        up = {0.0f, 0.0f, -1.0f};
    View v;
    v.view = glm::lookAt(eye, target, up);
    v.projection = glm::perspective(fovy, float(width) / float(height), near, far);
    v.width = width;
    v.height = height;
    return v;
}

float near_distance(const glm::mat4& p) {
    // GL perspective: p[3][2] = -2fn / (f - n), p[2][2] = -(f + n) / (f - n); infinite far too.
    return p[3][2] / (p[2][2] - 1.0f);
}

ClipPlanes clip_planes_for(const FrameDesc& frame, const VoxelState& state, glm::vec3 eye, float min_near) {
    float farthest = 0.0f;
    for (const SvoInstance& s : frame.svos) {
        // The SVO's box: its corner plus its three edges, 2^depth voxels long, in world metres.
        const float side = s.voxel_size * float(uint64_t{1} << std::min<uint32_t>(state.depth(s.svo), 63));
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner_svo(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1));
            const glm::vec3 corner = s.position + s.orientation * (side * corner_svo);
            farthest = std::max(farthest, glm::length(corner - eye));
        }
    }
    ClipPlanes planes;
    planes.far = std::max(kMinFarPlane, 1.01f * farthest + 1.0f);
    planes.near = std::max(min_near, planes.far * 1e-5f);
    return planes;
}

glm::mat4 with_clip_planes(glm::mat4 p, ClipPlanes planes) {
    // GL perspective: p[2][2] = -(f + n) / (f - n), p[3][2] = -2fn / (f - n); the rest of the
    // third column (an OpenXR frustum's offsets) does not depend on n or f.
    const float n = planes.near, f = planes.far;
    p[2][2] = -(f + n) / (f - n);
    p[3][2] = -2.0f * f * n / (f - n);
    return p;
}

float pixel_angle(const View& view) {
    // p[1][1] = 1 / tan(fovy / 2) for symmetric frusta and 2 / (tan_up - tan_down) for OpenXR's.
    return 2.0f / (view.projection[1][1] * float(view.height));
}

}  // namespace pv::render
