// eye_view.h — one eye: a GL-convention view and perspective projection (glm::perspective or an
// OpenXR frustum; any far plane, including infinite) drawn into a viewport of the bound
// framebuffer. The renderer, the menu panel and every frame source speak in these.
#pragma once

#include <glm/glm.hpp>

namespace pv::gl {

struct EyeView {
    glm::mat4 view{1.0f};        // T_eye_world
    glm::mat4 projection{1.0f};  // clip from eye
    int x = 0, y = 0;            // viewport origin, pixels
    int width = 0, height = 0;   // viewport size, pixels
};

}  // namespace pv::gl
