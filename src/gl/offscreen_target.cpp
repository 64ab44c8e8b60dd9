#include "polyvox/gl/offscreen_target.h"

#include <string>

#include "polyvox/gl/gl_check.h"

namespace pv::gl {

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
    GLuint names[2] = {0, 0};
    PV_CHECK_GL(glCreateTextures(GL_TEXTURE_2D, 2, names));
    colour_ = GlTexture(names[0]);
    depth_ = GlTexture(names[1]);
    PV_CHECK_GL(glTextureStorage2D(colour_.get(), 1, GL_RGBA8, width, height));
    PV_CHECK_GL(glTextureStorage2D(depth_.get(), 1, GL_DEPTH_COMPONENT32F, width, height));
    GLuint fbo = 0;
    PV_CHECK_GL(glCreateFramebuffers(1, &fbo));
    fbo_ = GlFramebuffer(fbo);
    PV_CHECK_GL(glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour_.get(), 0));
    PV_CHECK_GL(glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth_.get(), 0));
    const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("glCheckNamedFramebufferStatus: the " + std::to_string(width) + "x" +
                      std::to_string(height) + " RGBA8 + DEPTH32F framebuffer is incomplete (status " +
                      std::to_string(status) + ")");
}

void OffscreenTarget::bind() const {
    PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get()));
    PV_CHECK_GL(glViewport(0, 0, width_, height_));
}

std::vector<uint8_t> OffscreenTarget::read_rgba() const {
    std::vector<uint8_t> pixels(size_t(width_) * size_t(height_) * 4);
    PV_CHECK_GL(glGetTextureImage(colour_.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(pixels.size()),
                                  pixels.data()));
    return pixels;
}

std::vector<float> OffscreenTarget::read_depth() const {
    std::vector<float> depth(size_t(width_) * size_t(height_));
    PV_CHECK_GL(glGetTextureImage(depth_.get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(depth.size() * 4),
                                  depth.data()));
    return depth;
}

}  // namespace pv::gl
