// laser_beam.cpp — the laser as two camera-facing quads from one small program: the beam (a strip
// along the segment, turned about its axis towards the eye) and the dot (a disc at its end).
//
// Sections: shaders · construction · drawing.
#include "polyvox/ui/laser_beam.h"

#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/saved_draw_state.h"
#include "polyvox/gl/shader_program.h"

namespace pv::ui {

namespace {

// ---- shaders ----------------------------------------------------------------------------------

// No vertex buffer: four vertices of a strip, (0,0) (1,0) (0,1) (1,1), placed from uniforms.
constexpr const char* kBeamVertex = R"(#version 450 core
uniform mat4 clip_from_world;
uniform vec3 eye;          // the eye's position, world
uniform vec3 origin;       // the beam's start, world
uniform vec3 direction;    // unit
uniform float length_m;
uniform float half_width;
uniform float dot_radius;
uniform int part;          // 0: the beam, 1: the dot at its end
out vec2 local;            // beam: (0..1 along, -1..1 across); dot: -1..1 on both axes
void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    vec3 end = origin + direction * length_m;
    vec3 world;
    if (part == 0) {
        vec3 p = origin + direction * (length_m * corner.x);
        // Across: perpendicular to the beam and to the line of sight, so the strip faces the eye.
        // Looking straight along the beam there is no such direction; any perpendicular will do.
        vec3 across = cross(direction, eye - p);
        if (dot(across, across) < 1e-12)
            across = cross(direction, abs(direction.y) < 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0));
        world = p + normalize(across) * (half_width * (corner.y * 2.0 - 1.0));
        local = vec2(corner.x, corner.y * 2.0 - 1.0);
    } else {
        vec3 to_eye = eye - end;
        to_eye = dot(to_eye, to_eye) > 1e-12 ? normalize(to_eye) : -direction;
        vec3 right = normalize(cross(abs(to_eye.y) < 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0), to_eye));
        vec3 up = cross(to_eye, right);
        local = corner * 2.0 - 1.0;
        // Lifted a little towards the eye, so the surface the laser ends on does not hide it.
        world = end + to_eye * (0.25 * dot_radius) + (right * local.x + up * local.y) * dot_radius;
    }
    gl_Position = clip_from_world * vec4(world, 1.0);
}
)";

constexpr const char* kBeamFragment = R"(#version 450 core
uniform vec4 colour;       // straight alpha
uniform float end_alpha;   // the beam's opacity at its end, relative to its start
uniform int part;
in vec2 local;
out vec4 premultiplied;
void main() {
    float a = colour.a;
    if (part == 0) {
        a *= mix(1.0, end_alpha, local.x);
    } else if (dot(local, local) > 1.0) {
        discard;  // the dot is round
    }
    premultiplied = vec4(colour.rgb * a, a);
}
)";

}  // namespace

// ---- construction -----------------------------------------------------------------------------

LaserBeam::LaserBeam(const LaserBeamDesc& desc)
    : width_(desc.width_m > 0.0f ? desc.width_m : 0.003f),
      dot_radius_(desc.dot_radius_m > 0.0f ? desc.dot_radius_m : 0.006f),
      end_alpha_(desc.end_alpha >= 0.0f ? desc.end_alpha : 0.35f) {
    gl::require_gl45_core();
    program_ = gl::build_program({
        {GL_VERTEX_SHADER, {kBeamVertex, {"src/ui/laser_beam.cpp (laser vertex shader)"}}},
        {GL_FRAGMENT_SHADER, {kBeamFragment, {"src/ui/laser_beam.cpp (laser fragment shader)"}}},
    });
    const GLuint p = program_.get();
    clip_from_world_ = gl::uniform_location(p, "clip_from_world");
    eye_ = gl::uniform_location(p, "eye");
    origin_ = gl::uniform_location(p, "origin");
    direction_ = gl::uniform_location(p, "direction");
    length_ = gl::uniform_location(p, "length_m");
    half_width_ = gl::uniform_location(p, "half_width");
    dot_radius_uniform_ = gl::uniform_location(p, "dot_radius");
    part_ = gl::uniform_location(p, "part");
    colour_ = gl::uniform_location(p, "colour");
    end_alpha_uniform_ = gl::uniform_location(p, "end_alpha");
    GLuint vao = 0;
    PV_CHECK_GL(glCreateVertexArrays(1, &vao));
    vao_ = gl::GlVertexArray(vao);
}

// ---- drawing ----------------------------------------------------------------------------------

void LaserBeam::draw(const gl::EyeView& view, glm::vec3 origin, glm::vec3 direction, float length,
                     glm::vec4 colour, bool ends_on_hit) const {
    const float direction_length = glm::length(direction);
    if (!(length > 0.0f) || !(direction_length > 0.0f)) return;
    direction /= direction_length;

    const gl::SavedDrawState saved("LaserBeam::draw");

    const glm::mat4 clip_from_world = view.projection * view.view;
    const glm::vec3 eye = glm::vec3(glm::inverse(view.view)[3]);  // view is T_eye_world
    glViewport(view.x, view.y, view.width, view.height);
    glUseProgram(program_.get());
    glUniformMatrix4fv(clip_from_world_, 1, GL_FALSE, &clip_from_world[0][0]);
    glUniform3fv(eye_, 1, &eye[0]);
    glUniform3fv(origin_, 1, &origin[0]);
    glUniform3fv(direction_, 1, &direction[0]);
    glUniform1f(length_, length);
    glUniform1f(half_width_, 0.5f * width_);
    glUniform1f(dot_radius_uniform_, dot_radius_);
    glUniform4fv(colour_, 1, &colour[0]);
    glUniform1f(end_alpha_uniform_, end_alpha_);
    glBindVertexArray(vao_.get());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);  // thin and see-through: what comes later is not hidden by it
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    gl::check_gl("LaserBeam::draw: state for the beam", __FILE__, __LINE__);

    glUniform1i(part_, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    if (ends_on_hit) {
        glUniform1i(part_, 1);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    gl::check_gl("LaserBeam::draw: the beam and its dot", __FILE__, __LINE__);

    saved.restore();
}

}  // namespace pv::ui
