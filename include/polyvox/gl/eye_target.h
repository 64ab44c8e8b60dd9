// eye_target.h — where one eye is drawn this frame: a framebuffer over a colour texture that
// someone else owns (an OpenXR swapchain image) and a depth texture (the runtime's depth
// swapchain image, or one this target makes and keeps when the runtime gives none).
#pragma once

#include <cstdint>
#include <vector>

#include "polyvox/gl/gl_handle.h"

namespace pv::gl {

class EyeTarget {
public:
    EyeTarget();  // needs a current GL 4.5 context
    // Attaches `colour` and `depth` (0: a depth texture of this target's own, remade when the size
    // changes), checks that the framebuffer is complete, binds it and sets the viewport.
    // Throws GlError when the attachments do not make a complete framebuffer.
    void bind(GLuint colour, GLuint depth, int width, int height);
    GLuint framebuffer() const { return fbo_.get(); }

private:
    GlFramebuffer fbo_;
    GlTexture own_depth_;
    int own_depth_width_ = 0, own_depth_height_ = 0;
};

// The pixels of framebuffer `fbo` (0: the window's), bottom-up rows, RGBA8.
std::vector<uint8_t> read_framebuffer_rgba(GLuint fbo, int width, int height);

}  // namespace pv::gl
