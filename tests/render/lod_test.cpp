// Level of detail: the nodes each ray visits (the shader's debug counter) fall as the camera
// moves away, and match the CPU reference's count.
#include <iostream>
#include "polyvox/render/trace_constants.h"

#include "render_fixture.h"

namespace pv::render::test {
namespace {

TEST_F(RenderTest, NodesVisitedPerRayFallWithDistance) {
    const Scene s = scene("painted");
    const FrameDesc frame = bare_frame(s);
    const glm::vec3 dir = glm::normalize(s.eye - s.target);
    double nearest = 0.0;
    for (float distance : {1.0f, 2.0f, 4.0f, 8.0f}) {
        const View view = look_at(s.target + dir * distance, s.target, s.fovy, 96, 64);
        renderer_->set_counting(true);
        renderer_->reset_counters();
        render(frame, view);
        const TraceCounters gpu = renderer_->counters();
        const ReferenceImage ref = reference(frame, view);
        ASSERT_GT(gpu.rays, 0u) << "at " << distance << " m";
        EXPECT_NEAR(double(gpu.rays), double(ref.rays), 0.01 * double(ref.rays) + 2.0)
            << "at " << distance << " m";
        EXPECT_NEAR(gpu.visits_per_ray(), double(ref.total_visits) / double(ref.rays),
                    0.05 * double(ref.total_visits) / double(ref.rays))
            << "at " << distance << " m";
        // Rays that meet the painting: these walk down to the level the cone's footprint allows.
        ASSERT_GT(gpu.hit_rays, 0u) << "at " << distance << " m";
        const double per_ray = gpu.visits_per_hit_ray(),
                     ref_per_ray = double(ref.hit_visits) / double(ref.hit_rays);
        EXPECT_NEAR(per_ray, ref_per_ray, 0.05 * ref_per_ray) << "at " << distance << " m";
        std::cout << "at " << distance << " m: " << per_ray << " nodes per ray that meets material, "
                  << gpu.visits_per_ray() << " per ray\n";
        // Farther away, a ray stops on coarser nodes. Not a fall at every step: once the cone is
        // wider than the finest levels, a ray crosses several partly covered coarse nodes before
        // it is opaque, and at a few pixels across the silhouettes' rays dominate, so every view
        // is compared with the nearest (measured: 20.1, 14.3, 14.4, 14.5 nodes).
        if (distance == 1.0f)
            nearest = per_ray;
        else
            EXPECT_LT(per_ray, 0.9 * nearest) << "at " << distance << " m: " << per_ray << " nodes per ray";
    }
}

TEST_F(RenderTest, CountersStayZeroWhenNotCounting) {
    const Scene s = scene("sphere");
    renderer_->set_counting(false);
    renderer_->reset_counters();
    render(bare_frame(s), look_at(s.eye, s.target, s.fovy, 32, 32));
    EXPECT_EQ(renderer_->counters().rays, 0u);
}

TEST_F(RenderTest, VisitsOutputShowsTheCountAsGrey) {
    const Scene s = scene("sphere");
    FrameDesc frame = bare_frame(s);
    frame.output = PV_OUTPUT_VISITS;
    const View view = look_at(s.eye, s.target, s.fovy, 48, 32);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    size_t checked = 0;
    for (size_t p = 0; p < ref.visits.size(); ++p) {
        if (ref.visits[p] == 0) continue;
        const float expected = std::min(float(ref.visits[p]) / 64.0f, 1.0f) * 255.0f;
        EXPECT_NEAR(gpu.rgba[p * 4], expected, 0.1f * expected + 8.0f) << "pixel " << p;
        ++checked;
    }
    EXPECT_GT(checked, size_t(100));
}

}  // namespace
}  // namespace pv::render::test
