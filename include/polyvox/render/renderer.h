// renderer.h — the Renderer (design document 4.2.5): every SVO cone-traced per eye from the SSBO
// copy of the Data Buffer, then the floor grid, the selected SVO's outline and the brush previews.
//
// Use on the thread whose GL 4.5 context (gl::HeadlessGl or gl::WindowGl) is current:
//     Renderer r(state);
//     per frame: r.upload(); for each eye: r.draw(eye_view, frame); r.end_frame();
//
// Adaptive resolution (resolution_scale.h): below scale 1 the SVOs are traced into a smaller
// target and upscaled into the eye's viewport; the grid, outline and brush previews (and
// whatever the caller draws after) stay at full resolution. The scale is fixed for a frame at its
// first draw, so both eyes match, and chosen at end_frame() from the GPU time of earlier frames.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "polyvox/gl/gl_handle.h"
#include "polyvox/render/frame_timer.h"
#include "polyvox/render/node_mirror.h"
#include "polyvox/render/resolution_scale.h"
#include "polyvox/render/svo_draw.h"
#include "polyvox/render/view.h"

namespace pv::gl {
class OffscreenTarget;
}

namespace pv::render {

struct RendererOptions {
    ResolutionPolicy resolution;   // default: pinned at full scale
    uint32_t max_chunk_nodes = 0;  // nodes per texture range (0: the GL limit); tests lower it
};

struct TraceCounters {
    uint64_t rays = 0;        // fragments traced (one per SVO proxy fragment)
    uint64_t visits = 0;      // nodes visited by them
    uint64_t hit_rays = 0;    // of those, rays that met material
    uint64_t hit_visits = 0;  // nodes visited by the rays that met material
    double visits_per_ray() const { return rays ? double(visits) / double(rays) : 0.0; }
    double visits_per_hit_ray() const { return hit_rays ? double(hit_visits) / double(hit_rays) : 0.0; }
};

class Renderer {
public:
    // Throws gl::GlError when no GL 4.5 core context is current and BuildError when a shader of
    // shaders/ does not build.
    explicit Renderer(VoxelState& state, const RendererOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Copies what changed in the Data Buffer since the last call (all of it the first time or
    // after the capacity changed). Call once per frame, before the eyes are drawn.
    UploadStats upload();

    // Draws `frame` from `view` into the bound framebuffer's viewport (x, y, width, height),
    // clearing it first when `clear` is set. The framebuffer needs a depth attachment.
    void draw(const View& view, const FrameDesc& frame, bool clear = true);

    // Marks the frame's end, so the next upload waits only for what this frame drew, and feeds
    // the frame times that have come in to the resolution controller.
    void end_frame();

    // Adapt (with a frame budget) or pin the trace's scale; takes effect at the next frame.
    void set_resolution_policy(const ResolutionPolicy& policy) { resolution_.set_policy(policy); }
    const ResolutionController& resolution() const { return resolution_; }
    // The scale the next frame is traced at, and the last frame time measured (ms; 0: none yet).
    float resolution_scale() const { return resolution_.scale(); }
    double last_gpu_ms() const { return last_gpu_ms_; }

    // Debug counters: while counting, every traced fragment adds its nodes visited.
    void set_counting(bool on) { counting_ = on; }
    void reset_counters();
    TraceCounters counters() const;  // waits for the GPU

    DataPathChoice data_path() const { return data_path_; }
    const NodeMirror& mirror() const { return mirror_; }

private:
    void build_trace_program(int chunks);
    // Draws the SVOs' proxies; returns the rectangle they cover, in normalised device
    // coordinates (min x, min y, max x, max y; empty when min > max).
    glm::vec4 draw_svos(const View& view, const FrameDesc& frame, std::vector<SvoDraw>& draws);
    void upscale(const View& view, int traced_width, int traced_height);
    void draw_grid(const View& view, const glm::mat4& clip_from_world);
    void draw_guide(const SvoDraw& draw, const SymmetryGuide& guide);
    void draw_outline(const SvoDraw& draw);
    void draw_brush(const glm::mat4& clip_from_world, const BrushPreview& brush);

    VoxelState& state_;
    NodeMirror mirror_;
    DataPathChoice data_path_;
    gl::GlProgram trace_;
    int trace_chunks_ = 0;
    gl::GlProgram overlay_;
    gl::GlProgram grid_;
    gl::GlVertexArray proxy_vao_;
    gl::GlBuffer proxy_vbo_;
    size_t proxy_capacity_ = 0;
    gl::GlVertexArray mesh_vao_;
    gl::GlBuffer mesh_vbo_;
    GLint sphere_first_ = 0, sphere_count_ = 0, box_first_ = 0, box_count_ = 0, edges_first_ = 0,
          edges_count_ = 0;
    gl::GlVertexArray empty_vao_;
    gl::GlBuffer counters_;
    bool counting_ = false;
    std::vector<ProxyVertex> proxy_;

    ResolutionController resolution_;
    GpuFrameTimer timer_;
    gl::GlProgram upscale_;
    std::unique_ptr<gl::OffscreenTarget> traced_;  // the smaller target, sized for scale 1
    float frame_scale_ = 1.0f;                     // this frame's scale, fixed at its first draw
    bool frame_open_ = false;
    double last_gpu_ms_ = 0.0;
};

}  // namespace pv::render
