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

class RenderCompareTest : public RenderTest {
protected:
    struct Result {
        GpuImage gpu;
        ReferenceImage ref;
        Comparison c;
    };
    // Renders `frame` from `view` on the GPU and with the reference, compares them (depth within
    // `depth_tolerance` metres), expects agreement and saves both images when a check failed.
    Result render_and_compare(const std::string& name, const FrameDesc& frame, const View& view,
                              float depth_tolerance, float min_colour_fraction = 0.99f) {
        Result r{render(frame, view), reference(frame, view), {}};
        r.c = compare(r.gpu, r.ref, view, kColourTolerance, depth_tolerance);
        expect_agreement(r.c, min_colour_fraction);
        save_on_failure(name, r.gpu, r.ref);
        return r;
    }
    // The same for a built-in scene from its own camera, depth within one voxel.
    Result render_and_compare(const std::string& name, const Scene& s) {
        return render_and_compare(name, bare_frame(s), look_at(s.eye, s.target, s.fovy, kW, kH),
                                  s.svos[0].voxel_size);
    }
};

TEST_F(RenderCompareTest, SingleVoxel) {
    const Result r = render_and_compare("single_voxel", scene("voxel"));
    // The 5 cm voxel fills a good part of a 0.5 rad view from 0.23 m, and not all of it.
    EXPECT_GT(r.c.ref_covered, r.c.pixels / 20) << r.c.summary();
    EXPECT_LT(r.c.ref_covered, r.c.pixels / 2) << r.c.summary();
}

TEST_F(RenderCompareTest, Sphere) {
    const Result r = render_and_compare("sphere", scene("sphere"));
    EXPECT_GT(r.c.ref_covered, r.c.pixels / 10) << r.c.summary();
}

TEST_F(RenderCompareTest, BoxSeenFromInside) {
    const Result r = render_and_compare("room", scene("room"));
    // Inside a closed room every pixel sees a wall, the floor or the things on it.
    EXPECT_EQ(r.c.ref_covered, r.c.pixels) << r.c.summary();
}

TEST_F(RenderCompareTest, TwoRotatedSvosOfDifferentVoxelSizesOverlap) {
    const Scene s = scene("pair");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    render_and_compare("pair", frame, view, std::max(s.svos[0].voxel_size, s.svos[1].voxel_size));

    // Each SVO alone covers part of the image, and their projections overlap.
    FrameDesc only_a = frame, only_b = frame;
    only_a.svos = {s.svos[0]};
    only_b.svos = {s.svos[1]};
    const ReferenceImage ra = reference(only_a, view), rb = reference(only_b, view);
    size_t overlap = 0;
    for (size_t p = 0; p < ra.rgba.size(); ++p) overlap += ra.rgba[p].a >= 0.5f && rb.rgba[p].a >= 0.5f;
    EXPECT_GT(overlap, size_t(50));
}

TEST_F(RenderCompareTest, FarAwaySceneUsesCoarseLevels) {
    const Scene s = scene("sphere");
    const glm::vec3 dir = glm::normalize(s.eye - s.target);
    const View view = look_at(s.target + dir * 10.0f, s.target, s.fovy, kW, kH);
    // At 10 m a pixel spans about 9 leaf voxels, so the trace samples nodes of 8 voxels, three
    // levels above the leaves; depth agrees within such a node.
    const Result r = render_and_compare("far", bare_frame(s), view, 8.0f * s.svos[0].voxel_size, 0.95f);
    EXPECT_GT(r.c.ref_covered, size_t(40)) << r.c.summary();
    ASSERT_GT(r.ref.rays, 0u);
    // Root to an 8-voxel node is four levels: a handful of nodes per ray, not a leaf-deep walk.
    EXPECT_LT(double(r.ref.total_visits) / double(r.ref.rays), 12.0);
}

}  // namespace
}  // namespace pv::render::test
