// reference_tracer.h — the CPU reference of the renderer: the same cone trace, level-of-detail
// rule, light model, proxy coverage and compositing as shaders/svo_trace.frag, in plain C++ over
// a snapshot of the Voxel State. The render tests compare the GPU image with it.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/render/svo_draw.h"
#include "polyvox/render/view.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::render {

struct TraceResult {
    glm::vec3 colour{0.0f};  // premultiplied by alpha
    float alpha = 0.0f;
    float t_hit = -1.0f;  // SVO voxels along the unit ray; -1 when nothing contributed
    uint32_t visits = 0;  // nodes visited
};

// One SVO along one ray (SVO coordinates, |dir| = 1), starting no nearer than t_start.
TraceResult trace_svo(const std::vector<pv_node>& nodes, uint32_t root, uint32_t depth, glm::vec3 origin,
                      glm::vec3 dir, float t_start, float pixel_angle, glm::vec3 light, glm::vec3 up);

// The light model (docs/renderer.md), shared with shaders/light.glsl.
glm::vec3 shade(glm::vec3 albedo, glm::vec3 n, glm::vec3 dir, glm::vec3 light, glm::vec3 up);

struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<glm::vec4> rgba;   // bottom-up rows like glReadPixels; premultiplied over background
    std::vector<float> depth;      // window depth 0..1 as the depth buffer would hold; 1 = nothing
    std::vector<uint32_t> visits;  // nodes visited, summed over the SVOs traced at the pixel
    uint64_t rays = 0;             // rays traced (one per SVO proxy fragment)
    uint64_t total_visits = 0;
    uint64_t hit_rays = 0;  // rays that met material, and the nodes they visited
    uint64_t hit_visits = 0;
};

// Renders the SVOs of `frame` (not the overlays) as the GPU does into a viewport of
// view.width x view.height cleared to frame.background with depth 1.
ReferenceImage render_reference(const VoxelStateSnapshot& snapshot, const VoxelState& state,
                                const FrameDesc& frame, const View& view);

}  // namespace pv::render
