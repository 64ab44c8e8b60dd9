#pragma once

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "polyvox/gl/headless_gl.h"

namespace pv::render::test {

// Creating the context in SetUp turns "no GL available" into a test failure, not a skip.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override { gl_ = std::make_unique<gl::HeadlessGl>(); }
    void TearDown() override { gl_.reset(); }

    std::unique_ptr<gl::HeadlessGl> gl_;
};

// An RGBA8 colour attachment, bound for drawing while alive.
class Fbo {
public:
    Fbo(int w, int h) : w_(w), h_(h) {
        glCreateTextures(GL_TEXTURE_2D, 1, &tex_);
        glTextureStorage2D(tex_, 1, GL_RGBA8, w, h);
        glCreateFramebuffers(1, &fbo_);
        glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, tex_, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, w, h);
    }
    ~Fbo() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo_);
        glDeleteTextures(1, &tex_);
    }
    Fbo(const Fbo&) = delete;
    Fbo& operator=(const Fbo&) = delete;

    GLenum status() const { return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER); }

    std::vector<uint8_t> read_rgba() const {
        std::vector<uint8_t> pixels(static_cast<size_t>(w_) * static_cast<size_t>(h_) * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return pixels;
    }

    std::array<uint8_t, 4> read_pixel(int x, int y) const {
        std::array<uint8_t, 4> p{};
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
        return p;
    }

private:
    int w_, h_;
    GLuint fbo_ = 0, tex_ = 0;
};

}  // namespace pv::render::test
