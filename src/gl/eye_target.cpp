#include "polyvox/gl/eye_target.h"

#include <string>

#include "polyvox/gl/gl_check.h"

namespace pv::gl {

EyeTarget::EyeTarget() {
    GLuint name = 0;
    PV_CHECK_GL(glCreateFramebuffers(1, &name));
    fbo_ = GlFramebuffer(name);
}

void EyeTarget::bind(GLuint colour, GLuint depth, int width, int height) {
    if (depth == 0) {
        if (!own_depth_ || own_depth_width_ != width || own_depth_height_ != height) {
            GLuint name = 0;
            PV_CHECK_GL(glCreateTextures(GL_TEXTURE_2D, 1, &name));
            own_depth_ = GlTexture(name);
            PV_CHECK_GL(glTextureStorage2D(name, 1, GL_DEPTH_COMPONENT32F, width, height));
            own_depth_width_ = width;
            own_depth_height_ = height;
        }
        depth = own_depth_.get();
    }
    PV_CHECK_GL(glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, colour, 0));
    PV_CHECK_GL(glNamedFramebufferTexture(fbo_.get(), GL_DEPTH_ATTACHMENT, depth, 0));
    const GLenum status = glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("glCheckNamedFramebufferStatus: the eye's colour texture " + std::to_string(colour) +
                      " and depth texture " + std::to_string(depth) + " (" + std::to_string(width) + "x" +
                      std::to_string(height) + ") do not make a complete framebuffer (status " +
                      std::to_string(status) + ")");
    PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get()));
    PV_CHECK_GL(glViewport(0, 0, width, height));
}

std::vector<uint8_t> read_framebuffer_rgba(GLuint fbo, int width, int height) {
    std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
    PV_CHECK_GL(glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo));
    PV_CHECK_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
    PV_CHECK_GL(glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data()));
    return rgba;
}

}  // namespace pv::gl
