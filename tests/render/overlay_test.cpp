// Brush previews, the floor grid and the selected SVO's outline: drawn where they belong, in the
// brush's colour, and hidden behind the painting where the painting is nearer.
#include "render_fixture.h"

namespace pv::render::test {
namespace {

constexpr int kW = 96, kH = 64;

const uint8_t* at(const GpuImage& img, glm::vec3 world, const View& view) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(world, 1.0f);
    const int x = int((clip.x / clip.w * 0.5f + 0.5f) * float(kW)),
              y = int((clip.y / clip.w * 0.5f + 0.5f) * float(kH));
    return &img.rgba[(size_t(y) * kW + size_t(x)) * 4];
}

TEST_F(RenderTest, BrushPreviewShowsShapeColourAndIsOccluded) {
    const Scene s = scene("sphere");  // a 0.9 m sphere centred at (0, 1, 0)
    const View view = look_at({0.0f, 1.0f, 2.0f}, {0.0f, 1.0f, 0.0f}, 0.9f, kW, kH);
    FrameDesc frame = bare_frame(s);
    const GpuImage plain = render(frame, view);

    BrushPreview front;  // between the eye and the sphere
    front.position = {0.0f, 1.0f, 1.0f};
    front.extent = glm::vec3(0.1f);
    front.colour = {0.1f, 0.3f, 1.0f, 1.0f};
    BrushPreview hidden = front;  // behind the sphere
    hidden.position = {0.0f, 1.0f, -0.8f};
    frame.brushes = {front, hidden};
    const GpuImage with = render(frame, view);

    const uint8_t* p = at(with, front.position, view);
    const uint8_t* q = at(plain, front.position, view);
    EXPECT_GT(int(p[2]), int(q[2]) + 40) << "the preview tints the pixel blue";
    EXPECT_LT(int(p[0]), int(q[0])) << "and takes away the sphere's orange";
    // The hidden brush changes nothing outside the front brush's footprint.
    size_t changed = 0;
    const glm::vec4 c = view.projection * view.view * glm::vec4(front.position, 1.0f);
    const float cx = (c.x / c.w * 0.5f + 0.5f) * kW, cy = (c.y / c.w * 0.5f + 0.5f) * kH;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy) < 10.0f) continue;
            const size_t i = (size_t(y) * kW + size_t(x)) * 4;
            changed += std::abs(int(with.rgba[i]) - int(plain.rgba[i])) > 2;
        }
    EXPECT_EQ(changed, 0u);

    // A box tip covers more of its square footprint than an ellipsoid of the same extent.
    frame.brushes = {front};
    frame.brushes[0].extent = glm::vec3(0.3f);
    const GpuImage ellipsoid = render(frame, view);
    frame.brushes[0].shape = PV_TIP_BOX;
    const GpuImage box = render(frame, view);
    auto tinted = [&](const GpuImage& img) {
        size_t n = 0;
        for (size_t i = 0; i < img.rgba.size(); i += 4)
            n += int(img.rgba[i + 2]) > int(plain.rgba[i + 2]) + 20;
        return n;
    };
    EXPECT_GT(tinted(box), tinted(ellipsoid) + 20);
}

TEST_F(RenderTest, FloorGridLiesBelowTheHorizonOnly) {
    const Scene s = scene("voxel");
    FrameDesc frame = bare_frame(s);
    frame.svos.clear();
    frame.grid = true;
    const View view = look_at({0.0f, 1.6f, 0.0f}, {0.0f, 1.6f, -5.0f}, 1.0f, kW, kH);  // level gaze
    const GpuImage img = render(frame, view);
    size_t below = 0, above = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const bool lit = img.rgba[(size_t(y) * kW + size_t(x)) * 4 + 3] > 0;
            if (!lit) continue;
            (y < kH / 2 ? below : above) += 1;  // rows are bottom-up
        }
    EXPECT_GT(below, size_t(kW));  // lines, not an empty floor
    EXPECT_EQ(above, 0u);
}

TEST_F(RenderTest, SelectedSvoHasItsBoxOutlined) {
    const Scene s = scene("sphere");
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    FrameDesc frame = bare_frame(s);
    const GpuImage plain = render(frame, view);
    frame.selected = 0;
    const GpuImage outlined = render(frame, view);
    size_t outline = 0;
    for (size_t i = 0; i < plain.rgba.size(); i += 4)
        outline += outlined.rgba[i] > 200 && outlined.rgba[i + 1] > 150 && outlined.rgba[i + 2] < 120 &&
                   plain.rgba[i + 3] == 0;
    EXPECT_GT(outline, size_t(40));  // the visible box edges, outside the sphere
}

}  // namespace
}  // namespace pv::render::test

namespace pv::render::test {
namespace {

// The selected layer's symmetry guides: the mirror plane a see-through square as wide as the SVO,
// the radial axis a line, both hidden where the painting is nearer.
TEST_F(RenderTest, SymmetryGuidesShowThePlaneAndTheAxis) {
    const Scene s = scene("sphere");  // a 128-voxel SVO of 1 cm voxels, a ball inside
    const View view = look_at({0.0f, 1.0f, 2.5f}, {0.0f, 1.0f, 0.0f}, 1.0f, kW, kH);
    FrameDesc frame = bare_frame(s);
    const SvoInstance& svo = frame.svos[0];
    const glm::vec3 centre = svo.position + svo.orientation * glm::vec3(svo.voxel_size * 64.0f);
    const GpuImage plain = render(frame, view);

    // A plane across z through the SVO's centre: faces the eye, 1.28 m square.
    frame.guides = {{0, false, glm::vec3(64.0f), glm::vec3(0.0f, 0.0f, 1.0f)}};
    const GpuImage plane = render(frame, view);
    const glm::vec3 corner = centre + glm::vec3(0.6f, 0.6f, 0.0f);  // in the square, off the ball
    EXPECT_GT(int(at(plane, corner, view)[2]), int(at(plain, corner, view)[2]) + 15) << "tinted blue";
    const glm::vec3 outside = centre + glm::vec3(0.0f, 0.75f, 0.0f);  // above the square
    EXPECT_NEAR(int(at(plane, outside, view)[2]), int(at(plain, outside, view)[2]), 2);
    EXPECT_NEAR(int(at(plane, centre, view)[0]), int(at(plain, centre, view)[0]), 2) << "behind the ball";

    // A vertical radial axis: a line that sticks out above and below the ball.
    frame.guides = {{0, true, glm::vec3(64.0f), glm::vec3(0.0f, 2.0f, 0.0f)}};
    const GpuImage axis = render(frame, view);
    // A line on a pixel boundary lights the column on either side: the redder of the two.
    const auto red_near = [&](const GpuImage& img, glm::vec3 p) {
        return std::max(int(at(img, p - glm::vec3(0.02f, 0, 0), view)[0]),
                        int(at(img, p + glm::vec3(0.02f, 0, 0), view)[0]));
    };
    const glm::vec3 above = centre + glm::vec3(0.0f, 0.7f, 0.0f);
    EXPECT_GT(red_near(axis, above), red_near(plain, above) + 40) << "a pink line";
    const glm::vec3 beside = centre + glm::vec3(0.3f, 0.7f, 0.0f);
    EXPECT_NEAR(int(at(axis, beside, view)[0]), int(at(plain, beside, view)[0]), 2) << "and thin";
    const glm::vec3 beyond = centre + glm::vec3(0.0f, 0.85f, 0.0f);  // 1.2 x 1.28 m long: ends at 0.77
    EXPECT_NEAR(int(at(axis, beyond, view)[0]), int(at(plain, beyond, view)[0]), 2)
        << "and as long as the layer";
}

}  // namespace
}  // namespace pv::render::test
