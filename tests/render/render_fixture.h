// render_fixture.h — a GL context, a small Voxel State on PoCL, the Tool Executer and the
// Renderer, plus the comparison of a GPU image with the CPU reference's.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "builtin_scenes.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/render/reference_tracer.h"
#include "polyvox/render/renderer.h"
#include "support/test_runtime.h"

namespace pv::render::test {

struct GpuImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // bottom-up
    std::vector<float> depth;   // bottom-up window depth
};

struct Comparison {
    size_t pixels = 0;
    size_t coverage_agree = 0;  // both covered (alpha >= 0.5) or both not
    size_t both_covered = 0;
    size_t colour_close = 0;  // of both_covered: every channel within the tolerance
    size_t depth_close = 0;   // of both_covered with a depth on both sides: within the tolerance
    size_t depth_compared = 0;
    double mean_colour_error = 0.0;  // of both_covered, 0..1 per channel
    size_t gpu_covered = 0, ref_covered = 0;
    double coverage_fraction() const { return pixels ? double(coverage_agree) / double(pixels) : 0.0; }
    double colour_fraction() const {
        return both_covered ? double(colour_close) / double(both_covered) : 0.0;
    }
    double depth_fraction() const {
        return depth_compared ? double(depth_close) / double(depth_compared) : 0.0;
    }
    std::string summary() const;
};

// Distance along the view axis for a window depth of `projection` (GL conventions).
float view_distance(const glm::mat4& projection, float window_depth);

// colour_tolerance per channel (0..1); depth_tolerance in metres along the view axis.
Comparison compare(const GpuImage& gpu, const ReferenceImage& ref, const View& view, float colour_tolerance,
                   float depth_tolerance);

class RenderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    Scene scene(const std::string& name) { return build_builtin_scene(name, *state_, *executer_); }
    GpuImage render(const FrameDesc& frame, const View& view);
    ReferenceImage reference(const FrameDesc& frame, const View& view);
    // Writes both images under the build tree when a comparison fails, for a person to look at.
    void save_on_failure(const std::string& name, const GpuImage& gpu, const ReferenceImage& ref);

    std::unique_ptr<gl::HeadlessGl> gl_;
    std::unique_ptr<VoxelState> state_;
    std::unique_ptr<ToolExecuter> executer_;
    std::unique_ptr<Renderer> renderer_;
};

// The frame of a scene: its SVOs on a transparent background, no overlays.
FrameDesc bare_frame(const Scene& scene);

}  // namespace pv::render::test
