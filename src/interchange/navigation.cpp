#include "polyvox/interchange/navigation.h"

#include <algorithm>
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

namespace pv::interchange {

glm::vec3 stage_from_world(const Navigation& n, glm::vec3 p) {
    return n.position + n.orientation * (n.scale * p);
}

glm::vec3 world_from_stage(const Navigation& n, glm::vec3 p) {
    return glm::inverse(n.orientation) * (p - n.position) / n.scale;
}

glm::quat stage_from_world(const Navigation& n, glm::quat q) { return glm::normalize(n.orientation * q); }

glm::quat world_from_stage(const Navigation& n, glm::quat q) {
    return glm::normalize(glm::inverse(n.orientation) * q);
}

input::Pose world_from_stage(const Navigation& n, const input::Pose& pose) {
    return {world_from_stage(n, pose.position), world_from_stage(n, pose.orientation)};
}

Navigation drag_world(const Navigation& start, glm::vec3 hand_before, glm::vec3 hand_now) {
    Navigation n = start;
    n.position = start.position + (hand_now - hand_before);
    return n;
}

Navigation grab_world(const Navigation& start, glm::vec3 left_before, glm::vec3 right_before,
                      glm::vec3 left_now, glm::vec3 right_now, bool free_turn, float min_span) {
    const glm::vec3 m0 = 0.5f * (left_before + right_before), m1 = 0.5f * (left_now + right_now);
    glm::vec3 v0 = right_before - left_before, v1 = right_now - left_now;
    const float d0 = glm::length(v0), d1 = glm::length(v1);
    if (!(d0 >= min_span && d1 >= min_span)) return drag_world(start, m0, m1);
    const float scale = std::clamp(start.scale * d1 / d0, kMinWorldScale, kMaxWorldScale);
    const float ratio = scale / start.scale;
    glm::quat turn(1.0f, 0.0f, 0.0f, 0.0f);
    if (free_turn) {
        turn = glm::rotation(v0 / d0, v1 / d1);
    } else {
        // The turn of the hands' line seen from above; a line held nearly vertical has no heading,
        // so the world does not spin when the hands pass over each other.
        v0.y = v1.y = 0.0f;
        const float h0 = glm::length(v0), h1 = glm::length(v1);
        if (h0 >= min_span && h1 >= min_span) {
            const float angle = std::atan2(v0.z, v0.x) - std::atan2(v1.z, v1.x);
            turn = glm::angleAxis(angle, glm::vec3(0.0f, 1.0f, 0.0f));
        }
    }
    // Points of the world held at the midpoint stay there: the world turns and scales about it.
    Navigation n;
    n.scale = scale;
    n.orientation = glm::normalize(turn * start.orientation);
    n.position = m1 + turn * (ratio * (start.position - m0));
    return n;
}

bool usable(const Navigation& n) {
    const auto finite = [](float f) { return std::isfinite(f); };
    return finite(n.position.x) && finite(n.position.y) && finite(n.position.z) && finite(n.orientation.w) &&
           finite(n.orientation.x) && finite(n.orientation.y) && finite(n.orientation.z) &&
           n.scale >= kMinWorldScale && n.scale <= kMaxWorldScale;
}

}  // namespace pv::interchange
