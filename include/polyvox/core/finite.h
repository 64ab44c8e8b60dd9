// finite.h — whether values that came from outside (a file, a script, the runtime) are finite.
// One helper for every module, so "finite" means the same thing in the scene reader, the Engine
// and the input checks.
#pragma once

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pv {

inline bool finite(float v) { return std::isfinite(v); }
inline bool finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}
inline bool finite(glm::vec2 v) { return finite(&v.x, 2); }
inline bool finite(glm::vec3 v) { return finite(&v.x, 3); }
inline bool finite(glm::vec4 v) { return finite(&v.x, 4); }
inline bool finite(const glm::quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

}  // namespace pv
