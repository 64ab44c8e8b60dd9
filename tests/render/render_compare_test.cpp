// GPU cone trace vs the CPU reference on llvmpipe: coverage masks agree on >= 99.5 % of the
// pixels, colours within a small tolerance, depth within a voxel.
#include <glm/gtc/matrix_transform.hpp>

#include "render_fixture.h"

namespace pv::render::test {
namespace {

constexpr int kW = 128, kH = 96;
constexpr float kColourTolerance = 10.0f / 255.0f;

void expect_agreement(const Comparison& c, float min_colour_fraction = 0.99f) {
    EXPECT_GE(c.coverage_fraction(), 0.995) << c.summary();
    EXPECT_GE(c.colour_fraction(), min_colour_fraction) << c.summary();
    EXPECT_LT(c.mean_colour_error, 2.0 / 255.0) << c.summary();
    EXPECT_GE(c.depth_fraction(), 0.995) << c.summary();
}

TEST_F(RenderTest, SingleVoxel) {
    const Scene s = scene("voxel");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    const Comparison c = compare(gpu, ref, view, kColourTolerance, s.svos[0].voxel_size);
    // The 5 cm voxel fills a good part of a 0.5 rad view from 0.23 m, and not all of it.
    EXPECT_GT(c.ref_covered, c.pixels / 20) << c.summary();
    EXPECT_LT(c.ref_covered, c.pixels / 2) << c.summary();
    expect_agreement(c);
    save_on_failure("single_voxel", gpu, ref);
}

TEST_F(RenderTest, Sphere) {
    const Scene s = scene("sphere");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    const Comparison c = compare(gpu, ref, view, kColourTolerance, s.svos[0].voxel_size);
    EXPECT_GT(c.ref_covered, c.pixels / 10) << c.summary();
    expect_agreement(c);
    save_on_failure("sphere", gpu, ref);
}

TEST_F(RenderTest, BoxSeenFromInside) {
    const Scene s = scene("room");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    const Comparison c = compare(gpu, ref, view, kColourTolerance, s.svos[0].voxel_size);
    // Inside a closed room every pixel sees a wall, the floor or the things on it.
    EXPECT_EQ(c.ref_covered, c.pixels) << c.summary();
    expect_agreement(c);
    save_on_failure("room", gpu, ref);
}

TEST_F(RenderTest, TwoRotatedSvosOfDifferentVoxelSizesOverlap) {
    const Scene s = scene("pair");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    const float voxel = std::max(s.svos[0].voxel_size, s.svos[1].voxel_size);
    const Comparison c = compare(gpu, ref, view, kColourTolerance, voxel);
    expect_agreement(c);
    save_on_failure("pair", gpu, ref);

    // Each SVO alone covers part of the image, and their projections overlap.
    FrameDesc only_a = frame, only_b = frame;
    only_a.svos = {s.svos[0]};
    only_b.svos = {s.svos[1]};
    const ReferenceImage ra = reference(only_a, view), rb = reference(only_b, view);
    size_t overlap = 0;
    for (size_t p = 0; p < ra.rgba.size(); ++p) overlap += ra.rgba[p].a >= 0.5f && rb.rgba[p].a >= 0.5f;
    EXPECT_GT(overlap, size_t(50));
}

TEST_F(RenderTest, FarAwaySceneUsesCoarseLevels) {
    const Scene s = scene("sphere");
    const FrameDesc frame = bare_frame(s);
    const glm::vec3 dir = glm::normalize(s.eye - s.target);
    const View view = look_at(s.target + dir * 10.0f, s.target, s.fovy, kW, kH);
    const GpuImage gpu = render(frame, view);
    const ReferenceImage ref = reference(frame, view);
    // At 10 m a pixel spans about 9 leaf voxels, so the trace samples nodes of 8 voxels, three
    // levels above the leaves; depth agrees within such a node.
    const Comparison c = compare(gpu, ref, view, kColourTolerance, 8.0f * s.svos[0].voxel_size);
    EXPECT_GT(c.ref_covered, size_t(40)) << c.summary();
    expect_agreement(c, 0.95f);
    ASSERT_GT(ref.rays, 0u);
    // Root to an 8-voxel node is four levels: a handful of nodes per ray, not a leaf-deep walk.
    EXPECT_LT(double(ref.total_visits) / double(ref.rays), 12.0);
    save_on_failure("far", gpu, ref);
}

}  // namespace
}  // namespace pv::render::test
