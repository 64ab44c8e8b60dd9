#include "polyvox/interchange/layer.h"

namespace pv::interchange {

glm::vec3 layer_from_world(const Layer& layer, glm::vec3 world) {
    return glm::inverse(layer.orientation) * (world - layer.position) / layer.voxel_size;
}

glm::vec3 world_from_layer(const Layer& layer, glm::vec3 p) {
    return layer.position + layer.orientation * (layer.voxel_size * p);
}

glm::quat layer_from_world(const Layer& layer, glm::quat world) {
    return glm::normalize(glm::inverse(layer.orientation) * world);
}

glm::vec3 reflect(const MirrorPlane& plane, glm::vec3 p) {
    const glm::vec3 n = glm::normalize(plane.normal);
    return p - 2.0f * glm::dot(p - plane.point, n) * n;
}

glm::quat reflect(const MirrorPlane& plane, glm::quat q) {
    // The tip {R S u : u in the unit shape} reflected is {M R S u}. The shapes are symmetric under
    // flipping one of their own axes (F = diag(-1, 1, 1), which commutes with the diagonal S), so
    // it is also {(M R F) S u}, and M R F has determinant +1: a rotation.
    const glm::vec3 n = glm::normalize(plane.normal);
    const glm::mat3 m = glm::mat3(1.0f) - 2.0f * glm::outerProduct(n, n);
    const glm::mat3 f(glm::vec3(-1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    return glm::normalize(glm::quat_cast(m * glm::mat3_cast(q) * f));
}

}  // namespace pv::interchange
