#include "polyvox/render/renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/shader_program.h"
#include "polyvox/render/trace_constants.h"

namespace pv::render {
namespace {

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

// A unit-diameter sphere, a unit cube centred on the origin, and the 12 edges of [0, 1]^3.
void build_meshes(std::vector<MeshVertex>& out, GLint& sphere_first, GLint& sphere_count, GLint& box_first,
                  GLint& box_count, GLint& edges_first, GLint& edges_count) {
    constexpr int kRings = 12, kSegments = 24;
    sphere_first = GLint(out.size());
    auto at = [](int ring, int seg) {
        const float th = float(M_PI) * float(ring) / kRings, ph = 2.0f * float(M_PI) * float(seg) / kSegments;
        const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        return MeshVertex{0.5f * n, n};
    };
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const MeshVertex a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
            out.insert(out.end(), {a, b, c, a, c, d});
        }
    sphere_count = GLint(out.size()) - sphere_first;

    box_first = GLint(out.size());
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            glm::vec3 n(0.0f);
            n[axis] = side ? 1.0f : -1.0f;
            const glm::vec3 u =
                glm::vec3(n.y != 0.0f || n.z != 0.0f ? 1.0f : 0.0f, n.x != 0.0f ? 1.0f : 0.0f, 0.0f);
            const glm::vec3 v = glm::cross(n, u);
            const glm::vec3 c = 0.5f * n;
            const MeshVertex q[4] = {{c - 0.5f * u - 0.5f * v, n},
                                     {c + 0.5f * u - 0.5f * v, n},
                                     {c + 0.5f * u + 0.5f * v, n},
                                     {c - 0.5f * u + 0.5f * v, n}};
            out.insert(out.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        }
    box_count = GLint(out.size()) - box_first;

    edges_first = GLint(out.size());
    for (int a = 0; a < 8; ++a)
        for (int bit = 0; bit < 3; ++bit) {
            if (a & (1 << bit)) continue;
            const int b = a | (1 << bit);
            auto p = [](int i) { return glm::vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)); };
            out.push_back({p(a), glm::vec3(0.0f)});
            out.push_back({p(b), glm::vec3(0.0f)});
        }
    edges_count = GLint(out.size()) - edges_first;
}

void set_mat4(GLuint program, const char* name, const glm::mat4& m) {
    glProgramUniformMatrix4fv(program, gl::uniform_location(program, name), 1, GL_FALSE, glm::value_ptr(m));
}
void set_vec3(GLuint program, const char* name, const glm::vec3& v) {
    glProgramUniform3fv(program, gl::uniform_location(program, name), 1, glm::value_ptr(v));
}

}  // namespace

Renderer::Renderer(VoxelState& state, const RendererOptions& options)
    : state_(state),
      mirror_(options.max_chunk_nodes),
      data_path_(choose_data_path(state.runtime().device(), false)),
      resolution_(options.resolution) {
    build_trace_program(1);
    upscale_ = gl::build_program({{GL_VERTEX_SHADER, gl::load_shader("upscale.vert")},
                                  {GL_FRAGMENT_SHADER, gl::load_shader("upscale.frag")}});
    overlay_ = gl::build_program({{GL_VERTEX_SHADER, gl::load_shader("overlay.vert")},
                                  {GL_FRAGMENT_SHADER, gl::load_shader("overlay.frag")}});
    grid_ = gl::build_program({{GL_VERTEX_SHADER, gl::load_shader("grid.vert")},
                               {GL_FRAGMENT_SHADER, gl::load_shader("grid.frag")}});

    GLuint names[2] = {0, 0};
    PV_CHECK_GL(glCreateVertexArrays(2, names));
    proxy_vao_ = gl::GlVertexArray(names[0]);
    mesh_vao_ = gl::GlVertexArray(names[1]);
    PV_CHECK_GL(glCreateVertexArrays(1, names));
    empty_vao_ = gl::GlVertexArray(names[0]);
    PV_CHECK_GL(glCreateBuffers(2, names));
    proxy_vbo_ = gl::GlBuffer(names[0]);
    mesh_vbo_ = gl::GlBuffer(names[1]);
    PV_CHECK_GL(glCreateBuffers(1, names));
    counters_ = gl::GlBuffer(names[0]);
    PV_CHECK_GL(glNamedBufferStorage(counters_.get(), PV_COUNTER_COUNT * 4, nullptr, GL_DYNAMIC_STORAGE_BIT));
    reset_counters();

    // Proxy vertices: SVO position (location 0) and Head Buffer slot (location 1, an integer).
    const GLuint vao = proxy_vao_.get();
    PV_CHECK_GL(glVertexArrayVertexBuffer(vao, 0, proxy_vbo_.get(), 0, sizeof(ProxyVertex)));
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(ProxyVertex, svo_position));
    glVertexArrayAttribBinding(vao, 0, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribIFormat(vao, 1, 1, GL_UNSIGNED_INT, offsetof(ProxyVertex, slot));
    glVertexArrayAttribBinding(vao, 1, 0);
    gl::check_gl("proxy vertex array setup", __FILE__, __LINE__);

    std::vector<MeshVertex> mesh;
    build_meshes(mesh, sphere_first_, sphere_count_, box_first_, box_count_, edges_first_, edges_count_);
    PV_CHECK_GL(
        glNamedBufferStorage(mesh_vbo_.get(), GLsizeiptr(mesh.size() * sizeof(MeshVertex)), mesh.data(), 0));
    const GLuint mvao = mesh_vao_.get();
    PV_CHECK_GL(glVertexArrayVertexBuffer(mvao, 0, mesh_vbo_.get(), 0, sizeof(MeshVertex)));
    for (GLuint a = 0; a < 2; ++a) {
        glEnableVertexArrayAttrib(mvao, a);
        glVertexArrayAttribFormat(mvao, a, 3, GL_FLOAT, GL_FALSE, a == 0 ? 0 : GLuint(sizeof(glm::vec3)));
        glVertexArrayAttribBinding(mvao, a, 0);
    }
    gl::check_gl("overlay vertex array setup", __FILE__, __LINE__);
}

Renderer::~Renderer() = default;

void Renderer::build_trace_program(int chunks) {
    const std::string defines = "#define PV_DATA_CHUNKS " + std::to_string(chunks) + "\n";
    trace_ = gl::build_program({{GL_VERTEX_SHADER, gl::load_shader("svo_proxy.vert")},
                                {GL_FRAGMENT_SHADER, gl::load_shader("svo_trace.frag", defines)}});
    trace_chunks_ = chunks;
}

UploadStats Renderer::upload() {
    const UploadStats stats = mirror_.sync(state_);
    if (mirror_.chunks() != trace_chunks_) build_trace_program(mirror_.chunks());
    return stats;
}

void Renderer::end_frame() {
    mirror_.fence();
    for (const TimedFrame& t : timer_.end_frame(frame_scale_)) {
        last_gpu_ms_ = t.gpu_ms;
        resolution_.update(t.gpu_ms, t.scale);
    }
    frame_open_ = false;
}

void Renderer::reset_counters() {
    const uint32_t zero[PV_COUNTER_COUNT] = {};
    PV_CHECK_GL(glNamedBufferSubData(counters_.get(), 0, sizeof zero, zero));
}

TraceCounters Renderer::counters() const {
    uint32_t values[PV_COUNTER_COUNT] = {};
    PV_CHECK_GL(glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT));
    PV_CHECK_GL(glGetNamedBufferSubData(counters_.get(), 0, sizeof values, values));
    return {values[PV_COUNTER_RAYS], values[PV_COUNTER_VISITS], values[PV_COUNTER_HIT_RAYS],
            values[PV_COUNTER_HIT_VISITS]};
}

void Renderer::draw(const View& view, const FrameDesc& frame, bool clear) {
    if (mirror_.capacity() == 0) upload();  // a first frame without an explicit upload
    if (!frame_open_) {
        frame_scale_ = resolution_.scale();
        frame_open_ = true;
    }
    timer_.begin();
    // The caller's target: the traced image comes back to it, and so does the caller.
    GLint draw_fbo = 0, read_fbo = 0;
    PV_CHECK_GL(glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo));
    PV_CHECK_GL(glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo));
    auto bind_callers = [&] {
        PV_CHECK_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fbo)));
        PV_CHECK_GL(glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fbo)));
        PV_CHECK_GL(glViewport(view.x, view.y, view.width, view.height));
        glEnable(GL_SCISSOR_TEST);
        glScissor(view.x, view.y, view.width, view.height);
    };
    auto clear_to = [](const glm::vec4& c) {
        glClearColor(c.r * c.a, c.g * c.a, c.b * c.a, c.a);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        PV_CHECK_GL(glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT));
    };

    // The trace's own viewport: the eye's, or `scale` times it (per axis) in the smaller target.
    const float scale = frame.full_resolution ? 1.0f : frame_scale_;
    const int traced_w = std::max(1, int(std::lround(float(view.width) * scale)));
    const int traced_h = std::max(1, int(std::lround(float(view.height) * scale)));
    const bool scaled = scale < 1.0f && (traced_w < view.width || traced_h < view.height);
    View traced = view;
    if (scaled) {
        if (!traced_ || traced_->width() < view.width || traced_->height() < view.height) {
            const int w = std::max(view.width, traced_ ? traced_->width() : 0);
            const int h = std::max(view.height, traced_ ? traced_->height() : 0);
            traced_.reset();
            traced_ = std::make_unique<gl::OffscreenTarget>(w, h);
            PV_CHECK_GL(glTextureParameteri(traced_->colour_texture(), GL_TEXTURE_MIN_FILTER, GL_LINEAR));
            PV_CHECK_GL(glTextureParameteri(traced_->colour_texture(), GL_TEXTURE_MAG_FILTER, GL_LINEAR));
            for (GLuint t : {traced_->colour_texture(), traced_->depth_texture()}) {
                PV_CHECK_GL(glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE));
                PV_CHECK_GL(glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE));
            }
            PV_CHECK_GL(glTextureParameteri(traced_->depth_texture(), GL_TEXTURE_MIN_FILTER, GL_NEAREST));
            PV_CHECK_GL(glTextureParameteri(traced_->depth_texture(), GL_TEXTURE_MAG_FILTER, GL_NEAREST));
        }
        traced.x = 0;
        traced.y = 0;
        traced.width = traced_w;
        traced.height = traced_h;
        PV_CHECK_GL(glBindFramebuffer(GL_FRAMEBUFFER, traced_->framebuffer()));
        PV_CHECK_GL(glViewport(0, 0, traced_w, traced_h));
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, traced_w, traced_h);
        clear_to(glm::vec4(0.0f));  // transparent: the upscale composites it over the eye
    } else {
        bind_callers();
        if (clear) clear_to(frame.background);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // everything is premultiplied

    std::vector<SvoDraw> draws;
    const glm::vec4 ndc = draw_svos(traced, frame, draws);
    if (scaled) {
        bind_callers();
        if (clear) clear_to(frame.background);
        if (ndc.x < ndc.z && ndc.y < ndc.w) {
            // Only where the proxies were drawn, and the filter's reach (a traced pixel) beyond.
            const int margin = int(std::ceil(1.0f / scale)) + 1;
            const int x0 = std::max(
                view.x, view.x + int(std::floor((ndc.x * 0.5f + 0.5f) * float(view.width))) - margin);
            const int y0 = std::max(
                view.y, view.y + int(std::floor((ndc.y * 0.5f + 0.5f) * float(view.height))) - margin);
            const int x1 =
                std::min(view.x + view.width,
                         view.x + int(std::ceil((ndc.z * 0.5f + 0.5f) * float(view.width))) + margin);
            const int y1 =
                std::min(view.y + view.height,
                         view.y + int(std::ceil((ndc.w * 0.5f + 0.5f) * float(view.height))) + margin);
            if (x0 < x1 && y0 < y1) {
                glScissor(x0, y0, x1 - x0, y1 - y0);
                upscale(view, traced_w, traced_h);
                glScissor(view.x, view.y, view.width, view.height);
            }
        }
    }

    // Overlays test depth against the painting but do not write it: they are see-through.
    const glm::mat4 clip_from_world = view.projection * view.view;
    glDepthMask(GL_FALSE);
    if (frame.grid) draw_grid(view, clip_from_world);
    if (frame.selected >= 0 && size_t(frame.selected) < draws.size())
        draw_outline(draws[size_t(frame.selected)]);
    for (const SymmetryGuide& g : frame.guides)
        if (g.svo >= 0 && size_t(g.svo) < draws.size()) draw_guide(draws[size_t(g.svo)], g);
    for (const BrushPreview& b : frame.brushes) draw_brush(clip_from_world, b);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    // Nothing of ours stays current: a program deleted while current lives on until it is
    // replaced, and whoever saved and restores the binding (ImGui's backend does) would then
    // restore a name that no longer exists (GL_INVALID_VALUE).
    glUseProgram(0);
    gl::check_gl("Renderer::draw: overlays", __FILE__, __LINE__);
    timer_.end();
}

glm::vec4 Renderer::draw_svos(const View& view, const FrameDesc& frame, std::vector<SvoDraw>& draws) {
    // One draw per proxy, farthest first.
    draws.reserve(frame.svos.size());
    for (const SvoInstance& s : frame.svos) draws.push_back(make_svo_draw(s, state_.depth(s.svo), view));
    const std::vector<size_t> order = draw_order(draws);
    std::vector<std::pair<GLint, GLsizei>> ranges(draws.size());
    proxy_.clear();
    for (size_t i : order) {
        const GLint first = GLint(proxy_.size());
        append_proxy(draws[i], proxy_);
        ranges[i] = {first, GLsizei(GLint(proxy_.size()) - first)};
    }
    // Where the proxies fall on screen (normalised device coordinates): the upscale needs no more.
    // They lie beyond the cap plane, in front of the eye, so w > 0.
    glm::vec4 ndc(1.0f, 1.0f, -1.0f, -1.0f);
    for (size_t i : order)
        for (GLsizei k = 0; k < ranges[i].second; ++k) {
            const glm::vec4 c =
                draws[i].clip_from_svo * glm::vec4(proxy_[size_t(ranges[i].first + k)].svo_position, 1.0f);
            const glm::vec2 p =
                glm::clamp(glm::vec2(c) / std::max(c.w, 1e-30f), glm::vec2(-1.0f), glm::vec2(1.0f));
            ndc = glm::vec4(glm::min(glm::vec2(ndc), p), glm::max(glm::vec2(ndc.z, ndc.w), p));
        }
    if (proxy_.empty()) return ndc;
    const size_t bytes = proxy_.size() * sizeof(ProxyVertex);
    if (bytes > proxy_capacity_) {
        proxy_capacity_ = std::max(bytes, size_t(4096));
        PV_CHECK_GL(
            glNamedBufferData(proxy_vbo_.get(), GLsizeiptr(proxy_capacity_), nullptr, GL_STREAM_DRAW));
    }
    PV_CHECK_GL(glNamedBufferSubData(proxy_vbo_.get(), 0, GLsizeiptr(bytes), proxy_.data()));
    mirror_.bind();
    PV_CHECK_GL(glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PV_BINDING_COUNTERS, counters_.get()));
    const GLuint p = trace_.get();
    glUseProgram(p);
    glProgramUniform1ui(p, gl::uniform_location(p, "u_chunk_nodes"), mirror_.chunk_nodes());
    glProgramUniform1i(p, gl::uniform_location(p, "u_output"), frame.output);
    glProgramUniform1i(p, gl::uniform_location(p, "u_count"), counting_ ? 1 : 0);
    glBindVertexArray(proxy_vao_.get());
    for (size_t i : order) {
        if (ranges[i].second == 0) continue;
        const SvoDraw& d = draws[i];
        set_mat4(p, "u_clip_from_svo", d.clip_from_svo);
        set_vec3(p, "u_eye_svo", d.eye_svo);
        glProgramUniform4fv(p, gl::uniform_location(p, "u_near_svo"), 1, glm::value_ptr(d.near_svo));
        glProgramUniform1ui(p, gl::uniform_location(p, "u_depth"), d.depth);
        glProgramUniform1f(p, gl::uniform_location(p, "u_pixel_angle"), d.pixel_angle);
        set_vec3(p, "u_light_svo", d.light_svo);
        set_vec3(p, "u_up_svo", d.up_svo);
        glDrawArrays(GL_TRIANGLES, ranges[i].first, ranges[i].second);
    }
    gl::check_gl("Renderer::draw: SVO trace draws", __FILE__, __LINE__);
    return ndc;
}

void Renderer::upscale(const View& view, int traced_width, int traced_height) {
    const GLuint p = upscale_.get();
    glUseProgram(p);
    glProgramUniform4f(p, gl::uniform_location(p, "u_dest"), float(view.x), float(view.y), float(view.width),
                       float(view.height));
    glProgramUniform2f(p, gl::uniform_location(p, "u_source"), float(traced_width), float(traced_height));
    glProgramUniform2f(p, gl::uniform_location(p, "u_texture"), float(traced_->width()),
                       float(traced_->height()));
    glBindTextureUnit(0, traced_->colour_texture());
    glBindTextureUnit(1, traced_->depth_texture());
    glBindVertexArray(empty_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTextureUnit(0, 0);
    glBindTextureUnit(1, 0);
    gl::check_gl("Renderer::draw: upscale of the traced image", __FILE__, __LINE__);
}

void Renderer::draw_grid(const View& view, const glm::mat4& clip_from_world) {
    const GLuint p = grid_.get();
    const glm::vec3 eye = glm::vec3(glm::inverse(view.view)[3]);
    glUseProgram(p);
    set_mat4(p, "u_clip_from_world", clip_from_world);
    set_vec3(p, "u_centre", glm::vec3(eye.x, 0.0f, eye.z));
    glProgramUniform1f(p, gl::uniform_location(p, "u_radius"), 20.0f);
    glProgramUniform1f(p, gl::uniform_location(p, "u_spacing"), 0.1f);
    glBindVertexArray(empty_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
}

void Renderer::draw_outline(const SvoDraw& draw) {
    const GLuint p = overlay_.get();
    glUseProgram(p);
    // clip_from_svo already includes the eye; the outline's model is the box [0, extent]^3.
    set_mat4(p, "u_clip_from_model",
             draw.clip_from_svo * glm::scale(glm::mat4(1.0f), glm::vec3(draw.extent)));
    glProgramUniformMatrix3fv(p, gl::uniform_location(p, "u_world_normal"), 1, GL_FALSE,
                              glm::value_ptr(glm::mat3(1.0f)));
    glProgramUniform4f(p, gl::uniform_location(p, "u_colour"), 1.0f, 0.78f, 0.25f, 1.0f);
    glDepthFunc(GL_LEQUAL);
    glBindVertexArray(mesh_vao_.get());
    glDrawArrays(GL_LINES, edges_first_, edges_count_);
    glDepthFunc(GL_LESS);
}

void Renderer::draw_guide(const SvoDraw& draw, const SymmetryGuide& g) {
    const float length = glm::length(g.direction);
    if (!(length > 0.0f)) return;
    const glm::vec3 n = g.direction / length;
    const glm::vec3 t =
        glm::normalize(glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 b = glm::cross(n, t);
    const float side = draw.extent;
    glm::mat4 model(1.0f);
    if (g.axis) {
        // The outline's first edge, (0,0,0) to (1,0,0), laid along the axis 1.2 times the SVO's
        // side: a line, so it is a pixel wide at any distance.
        model[0] = glm::vec4(n * 1.2f * side, 0.0f);
        model[3] = glm::vec4(g.point - n * 0.6f * side, 1.0f);
    } else {
        // The unit box (centred) as a square slab one voxel thick, as wide as the SVO.
        model[0] = glm::vec4(t * side, 0.0f);
        model[1] = glm::vec4(b * side, 0.0f);
        model[2] = glm::vec4(n, 0.0f);
        model[3] = glm::vec4(g.point, 1.0f);
    }
    const GLuint p = overlay_.get();
    glUseProgram(p);
    set_mat4(p, "u_clip_from_model", draw.clip_from_svo * model);
    glProgramUniformMatrix3fv(p, gl::uniform_location(p, "u_world_normal"), 1, GL_FALSE,
                              glm::value_ptr(glm::mat3(0.0f)));  // unlit: the same tint from every side
    glBindVertexArray(mesh_vao_.get());
    if (g.axis) {
        glProgramUniform4f(p, gl::uniform_location(p, "u_colour"), 1.0f, 0.45f, 0.85f, 0.9f);
        glDrawArrays(GL_LINES, edges_first_, 2);
    } else {
        glProgramUniform4f(p, gl::uniform_location(p, "u_colour"), 0.35f, 0.8f, 1.0f, 0.16f);
        glDrawArrays(GL_TRIANGLES, box_first_, box_count_);
    }
}

void Renderer::draw_brush(const glm::mat4& clip_from_world, const BrushPreview& b) {
    const GLuint p = overlay_.get();
    glUseProgram(p);
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), b.position) * glm::mat4_cast(b.orientation) *
                            glm::scale(glm::mat4(1.0f), b.extent);
    set_mat4(p, "u_clip_from_model", clip_from_world * model);
    const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(model)));
    glProgramUniformMatrix3fv(p, gl::uniform_location(p, "u_world_normal"), 1, GL_FALSE,
                              glm::value_ptr(normal));
    // Translucent, so the painting under the tip stays visible.
    glProgramUniform4f(p, gl::uniform_location(p, "u_colour"), b.colour.r, b.colour.g, b.colour.b, 0.45f);
    glBindVertexArray(mesh_vao_.get());
    if (b.shape == PV_TIP_BOX)
        glDrawArrays(GL_TRIANGLES, box_first_, box_count_);
    else
        glDrawArrays(GL_TRIANGLES, sphere_first_, sphere_count_);
}

}  // namespace pv::render
