#include "polyvox/render/view.h"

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

float pixel_angle(const View& view) {
    // p[1][1] = 1 / tan(fovy / 2) for symmetric frusta and 2 / (tan_up - tan_down) for OpenXR's.
    return 2.0f / (view.projection[1][1] * float(view.height));
}

}  // namespace pv::render
