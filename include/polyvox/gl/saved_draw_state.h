// saved_draw_state.h — the GL state an overlay drawn into someone else's frame changes (program,
// vertex array, depth test and mask, blending, culling, scissor, viewport), read before it draws
// and put back after, so that the caller's next draw is not disturbed.
#pragma once

#include <glad/gl.h>

namespace pv::gl {

class SavedDrawState {
public:
    // Reads the state (the current GL context's); throws GlError naming `who` when that fails.
    explicit SavedDrawState(const char* who);
    // Puts it back; throws GlError naming `who` when that fails.
    void restore() const;

private:
    const char* who_;
    GLint program_ = 0, vao_ = 0, depth_func_ = 0, viewport_[4] = {0, 0, 0, 0};
    GLint blend_src_rgb_ = 0, blend_dst_rgb_ = 0, blend_src_alpha_ = 0, blend_dst_alpha_ = 0;
    GLboolean depth_mask_ = GL_TRUE, blend_ = GL_FALSE, depth_test_ = GL_FALSE, cull_ = GL_FALSE,
              scissor_ = GL_FALSE;
};

}  // namespace pv::gl
