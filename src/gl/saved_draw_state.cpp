#include "polyvox/gl/saved_draw_state.h"

#include <string>

#include "polyvox/gl/gl_check.h"

namespace pv::gl {
namespace {

void set_enabled(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }

}  // namespace

SavedDrawState::SavedDrawState(const char* who) : who_(who) {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_DEPTH_FUNC, &depth_func_);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb_);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb_);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_alpha_);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_alpha_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    blend_ = glIsEnabled(GL_BLEND);
    depth_test_ = glIsEnabled(GL_DEPTH_TEST);
    cull_ = glIsEnabled(GL_CULL_FACE);
    scissor_ = glIsEnabled(GL_SCISSOR_TEST);
    check_gl((std::string(who_) + ": reading the GL state to restore").c_str(), __FILE__, __LINE__);
}

void SavedDrawState::restore() const {
    glBindVertexArray(GLuint(vao_));
    glUseProgram(GLuint(program_));
    glDepthFunc(GLenum(depth_func_));
    glDepthMask(depth_mask_);
    glBlendFuncSeparate(GLenum(blend_src_rgb_), GLenum(blend_dst_rgb_), GLenum(blend_src_alpha_),
                        GLenum(blend_dst_alpha_));
    set_enabled(GL_BLEND, blend_);
    set_enabled(GL_DEPTH_TEST, depth_test_);
    set_enabled(GL_CULL_FACE, cull_);
    set_enabled(GL_SCISSOR_TEST, scissor_);
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    check_gl((std::string(who_) + ": restoring the GL state").c_str(), __FILE__, __LINE__);
}

}  // namespace pv::gl
