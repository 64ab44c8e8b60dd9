// laser_beam.h — the controller's laser drawn in the world: a thin solid beam from the hand along
// its aim for a given length, fading towards its far end, and a small dot where it ends when it
// ends on something (the menu panel). Camera-facing, so it is equally wide from any side.
//
// Depth tested (LESS) against what the eye's framebuffer already holds, so painted geometry and
// the panel in front of it hide it; it writes no depth, so it hides nothing drawn after it.
// Premultiplied blending, like the panel.
//
// Needs a current GL 4.5 core context (HeadlessGl or WindowGl, glad loaded).
//
// Per eye, after the scene and the panel:
//     beam.draw(view, aim.position, aim_forward, hit ? hit->distance : kMaxLength, colour, hit.has_value());
#pragma once

#include <glm/glm.hpp>

#include "polyvox/gl/eye_view.h"
#include "polyvox/gl/gl_handle.h"

namespace pv::ui {

struct LaserBeamDesc {
    float width_m = 0;       // 0: 3 mm across
    float dot_radius_m = 0;  // 0: 6 mm
    float end_alpha = -1;    // the beam's opacity at its end, as a fraction of its start's; <0: 0.35
};

class LaserBeam {
public:
    // Throws gl::GlError without a current GL 4.5 core context, BuildError when its shader does
    // not build.
    explicit LaserBeam(const LaserBeamDesc& desc = {});

    // Draws the segment origin + [0, length] * direction (world metres; direction need not be
    // unit length) into the bound framebuffer's `view` viewport, in `colour` (straight alpha); with
    // ends_on_hit, also a dot at its end facing the eye. Nothing for length <= 0 or a zero
    // direction. Restores the GL state it changes; throws gl::GlError when a GL call fails.
    void draw(const gl::EyeView& view, glm::vec3 origin, glm::vec3 direction, float length, glm::vec4 colour,
              bool ends_on_hit) const;

    float width() const { return width_; }
    float dot_radius() const { return dot_radius_; }

private:
    float width_, dot_radius_, end_alpha_;
    gl::GlProgram program_;
    gl::GlVertexArray vao_;
    GLint clip_from_world_ = -1, eye_ = -1, origin_ = -1, direction_ = -1, length_ = -1;
    GLint half_width_ = -1, dot_radius_uniform_ = -1, part_ = -1, colour_ = -1, end_alpha_uniform_ = -1;
};

}  // namespace pv::ui
