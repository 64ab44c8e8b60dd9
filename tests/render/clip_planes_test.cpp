// Clip planes from the scene's size: a painting a kilometre across renders whole (it rendered
// blank behind the fixed 1000 m far plane), and replacing the planes of a projection keeps its
// field of view.
#include <glm/gtc/matrix_transform.hpp>

#include "render_fixture.h"

namespace pv::render::test {
namespace {

// The "sphere" scene (a ball in a 128-voxel SVO) blown up to 1 km across, its box 1.5 to 2.5 km
// ahead along -z.
FrameDesc kilometre_ball(const Scene& s) {
    FrameDesc frame = bare_frame(s);
    frame.svos[0].voxel_size = 1000.0f / 128.0f;
    frame.svos[0].position = {-500.0f, -500.0f, -2500.0f};
    return frame;
}

TEST_F(RenderTest, FarPlaneHoldsTheFarthestCornerOfTheScene) {
    const FrameDesc frame = kilometre_ball(scene("sphere"));
    // Seen from the origin the farthest corner is (500, 500, -2500): sqrt(6.75e6) = 2598.1 m.
    const ClipPlanes planes = clip_planes_for(frame, *state_, glm::vec3(0.0f));
    EXPECT_GE(planes.far, 2598.1f);
    EXPECT_LE(planes.far, 1.05f * 2598.1f + 2.0f);
    EXPECT_FLOAT_EQ(planes.near, 0.05f);  // 2598 / 1e5 is nearer than the least asked for
    // From 100 km behind, the farthest corner is 102.5 km away: a 24-bit depth buffer wants the
    // near plane about a metre out.
    const ClipPlanes far_away = clip_planes_for(frame, *state_, glm::vec3(0.0f, 0.0f, 1e5f));
    EXPECT_GE(far_away.far, 102502.0f);
    EXPECT_GT(far_away.near, 1.0f);
    EXPECT_LT(far_away.near, 1.2f);
    // An empty scene still holds the floor grid and the hands.
    EXPECT_GE(clip_planes_for(FrameDesc{}, *state_, glm::vec3(0.0f)).far, 100.0f);
}

TEST_F(RenderTest, KilometreSceneRendersWholeWithItsClipPlanes) {
    const FrameDesc frame = kilometre_ball(scene("sphere"));
    const glm::vec3 eye(0.0f), target(0.0f, 0.0f, -1.0f);
    const ClipPlanes planes = clip_planes_for(frame, *state_, eye);
    const auto centre_alpha = [&](float near, float far) {
        const GpuImage image = render(frame, look_at(eye, target, 0.9f, 64, 48, near, far));
        return image.rgba[(size_t(24) * 64 + 32) * 4 + 3];
    };
    // The ball's near side is over 1500 m away along the view axis: behind a 1000 m far plane it
    // is gone; with the scene's planes it covers the middle of the picture.
    EXPECT_EQ(centre_alpha(0.05f, 1000.0f), 0);
    EXPECT_GT(centre_alpha(planes.near, planes.far), 200);
}

TEST(ClipPlanes, ReplacingThePlanesMatchesAFreshProjection) {
    const glm::mat4 before = glm::perspective(0.9f, 1.5f, 0.05f, 100.0f);
    const glm::mat4 expected = glm::perspective(0.9f, 1.5f, 0.2f, 5000.0f);
    const glm::mat4 after = with_clip_planes(before, {0.2f, 5000.0f});
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(after[c][r], expected[c][r], 1e-6f * (1.0f + std::abs(expected[c][r])));
    // An OpenXR frustum's off-centre terms are kept (glm::frustum with l != -r, b != -t).
    const glm::mat4 xr = glm::frustum(-0.04f, 0.05f, -0.045f, 0.035f, 0.05f, 100.0f);
    const glm::mat4 xr_expected = glm::frustum(-0.16f, 0.2f, -0.18f, 0.14f, 0.2f, 5000.0f);
    const glm::mat4 xr_after = with_clip_planes(xr, {0.2f, 5000.0f});
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(xr_after[c][r], xr_expected[c][r], 1e-5f * (1.0f + std::abs(xr_expected[c][r])));
}

}  // namespace
}  // namespace pv::render::test
