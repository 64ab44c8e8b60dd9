// offscreen_target.h — a framebuffer with an RGBA8 colour and a 32-bit float depth texture: what
// `polyvox render`, the render tests and the benchmark draw into.
#pragma once

#include <cstdint>
#include <vector>

#include "polyvox/gl/gl_handle.h"

namespace pv::gl {

class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);  // throws GlError when incomplete
    void bind() const;                       // for drawing, viewport = whole target

    int width() const { return width_; }
    int height() const { return height_; }
    std::vector<uint8_t> read_rgba() const;  // bottom-up rows, 4 bytes a pixel
    std::vector<float> read_depth() const;   // bottom-up rows, window depth 0..1

    GLuint framebuffer() const { return fbo_.get(); }
    GLuint colour_texture() const { return colour_.get(); }
    GLuint depth_texture() const { return depth_.get(); }

private:
    int width_, height_;
    GlTexture colour_, depth_;
    GlFramebuffer fbo_;
};

}  // namespace pv::gl
