// Adaptive resolution on llvmpipe: the demo scene traced at a pinned half scale and upscaled
// looks like the full-scale image (colour close on average, the silhouette within an edge band),
// the overlays are drawn at full resolution all the same, and the renderer steps its scale from
// the GPU times it measures. The oracle is the full-scale image, which render_compare_test holds
// to the CPU reference.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "render_fixture.h"

namespace pv::render::test {
namespace {

constexpr int kW = 160, kH = 100;

ResolutionPolicy pinned(float scale) {
    ResolutionPolicy p;
    p.pinned = scale;
    return p;
}

bool covered(const GpuImage& g, size_t p) { return g.rgba[p * 4 + 3] >= 128; }

// Chebyshev distance (pixels) from each pixel to the nearest pixel whose coverage differs from
// a neighbour's: the silhouette.
std::vector<int> distance_to_edge(const GpuImage& g) {
    const int w = g.width, h = g.height;
    std::vector<int> d(size_t(w) * size_t(h), 1 << 20);
    auto at = [&](int x, int y) { return size_t(y) * size_t(w) + size_t(x); };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < w && ny < h &&
                        covered(g, at(x, y)) != covered(g, at(nx, ny)))
                        d[at(x, y)] = 0;
                }
    // Two passes of the chamfer sweep with unit weights give the Chebyshev distance.
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int& v = d[at(x, y)];
            if (x > 0) v = std::min(v, d[at(x - 1, y)] + 1);
            if (y > 0) v = std::min(v, d[at(x, y - 1)] + 1);
            if (x > 0 && y > 0) v = std::min(v, d[at(x - 1, y - 1)] + 1);
            if (x + 1 < w && y > 0) v = std::min(v, d[at(x + 1, y - 1)] + 1);
        }
    for (int y = h - 1; y >= 0; --y)
        for (int x = w - 1; x >= 0; --x) {
            int& v = d[at(x, y)];
            if (x + 1 < w) v = std::min(v, d[at(x + 1, y)] + 1);
            if (y + 1 < h) v = std::min(v, d[at(x, y + 1)] + 1);
            if (x + 1 < w && y + 1 < h) v = std::min(v, d[at(x + 1, y + 1)] + 1);
            if (x > 0 && y + 1 < h) v = std::min(v, d[at(x - 1, y + 1)] + 1);
        }
    return d;
}

// Mean absolute difference of the colour channels (0..1), over every pixel; `shift` moves b
// right by that many pixels (the edge column repeats), for the control below.
double mean_abs_difference(const GpuImage& a, const GpuImage& b, int shift = 0) {
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const size_t p = size_t(y) * size_t(a.width) + size_t(x);
            const size_t q = size_t(y) * size_t(a.width) + size_t(std::clamp(x - shift, 0, a.width - 1));
            for (int k = 0; k < 3; ++k)
                sum += std::abs(int(a.rgba[p * 4 + size_t(k)]) - int(b.rgba[q * 4 + size_t(k)]));
        }
    return sum / 255.0 / 3.0 / double(a.width) / double(a.height);
}

class AdaptiveResolutionTest : public RenderTest {
protected:
    GpuImage render_at(float scale, const FrameDesc& frame, const View& view) {
        renderer_->set_resolution_policy(pinned(scale));
        return render(frame, view);
    }
};

// The demo scene ("painted", the benchmark's) needs more nodes than the fixture's 2^18 (381 k):
// starting at 2^20 spares build_builtin_scene its growths.
class DemoSceneTest : public AdaptiveResolutionTest {
protected:
    void SetUp() override {
        gl_ = std::make_unique<gl::HeadlessGl>();
        state_ = std::make_unique<VoxelState>(pv::test::runtime(),
                                              VoxelStateDesc{.capacity_nodes = 1u << 20, .max_svos = 8});
        executer_ = std::make_unique<ToolExecuter>(*state_);
        renderer_ = std::make_unique<Renderer>(*state_);
    }
};

TEST_F(DemoSceneTest, HalfScaleUpscaledLooksLikeFullScale) {
    const Scene s = scene("painted");
    const FrameDesc frame = bare_frame(s);
    // From the scene's own side, closer: the two dabs and the stroke across them fill the view.
    const glm::vec3 centre = s.svos[0].position + s.svos[0].voxel_size * glm::vec3(255.0f, 105.0f, 250.0f);
    const View view = look_at(centre + 1.5f * glm::normalize(s.eye - s.target), centre, s.fovy, kW, kH);
    const GpuImage full = render_at(1.0f, frame, view);
    const GpuImage half = render_at(0.5f, frame, view);
    ASSERT_EQ(renderer_->resolution_scale(), 0.5f);

    // The silhouette: at half scale a traced pixel spans 2 x 2 of the eye's, and the bilinear
    // upscale places an edge within one traced pixel of where it was, so coverage may differ
    // only within 2 pixels of the full-scale silhouette.
    const std::vector<int> edge = distance_to_edge(full);
    size_t full_covered = 0, differ = 0, differ_off_band = 0;
    for (size_t p = 0; p < edge.size(); ++p) {
        full_covered += covered(full, p);
        if (covered(full, p) == covered(half, p)) continue;
        ++differ;
        if (edge[p] > 2) ++differ_off_band;
    }
    EXPECT_GT(full_covered, edge.size() / 10);  // the painting fills a good part of the view
    EXPECT_EQ(differ_off_band, 0u) << differ << " pixels differ in coverage";

    // Colour: inside the silhouette both images shade the same surfaces (half scale samples
    // nodes up to one level coarser: its cone is twice as wide); the differences are the blur of
    // colour edges and the silhouette band, which an upscale by two must leave at about a pixel.
    // The bound, calibrated on the image itself: closer to the full-scale image than that image
    // moved by 1.5 pixels (the mean of its 1- and 2-pixel shifts). Measured: 0.0091 against
    // 0.0087 and 0.0149 (0.0118); an upscale that misplaced or mirrored the image, or lost its
    // filtering, would not pass.
    const double mad = mean_abs_difference(full, half);
    const double shift1 = mean_abs_difference(full, full, 1), shift2 = mean_abs_difference(full, full, 2);
    std::cout << "mean absolute difference: half scale " << mad << "; full scale shifted 1 px " << shift1
              << ", 2 px " << shift2 << "; coverage differs on " << differ << " pixels\n";
    EXPECT_LT(mad, 0.5 * (shift1 + shift2));

    // Depth where the full-scale surface is smooth (no silhouette or depth step within two
    // pixels, where the upscale takes the nearest of four depths): a sample is a node no larger
    // than the cone's footprint (at half scale, twice the full-scale one), entered up to its
    // diagonal before the surface; so within 3 half-scale footprints (sqrt(3) x (1 + 1/2) of one).
    const float pixel_angle_half = 2.0f * pixel_angle(view);
    size_t compared = 0, close = 0;
    for (int y = 2; y + 2 < kH; ++y)
        for (int x = 2; x + 2 < kW; ++x) {
            const size_t p = size_t(y) * kW + size_t(x);
            if (!covered(half, p)) continue;
            const float zf = view_distance(view.projection, full.depth[p]);
            const float tolerance = 3.0f * pixel_angle_half * zf;
            bool smooth = true;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const size_t q = size_t(y + dy) * kW + size_t(x + dx);
                    smooth = smooth && covered(full, q) &&
                             std::abs(view_distance(view.projection, full.depth[q]) - zf) <= tolerance;
                }
            if (!smooth) continue;
            ++compared;
            close += std::abs(zf - view_distance(view.projection, half.depth[p])) <= tolerance;
        }
    ASSERT_GT(compared, 1000u);
    EXPECT_GE(double(close) / double(compared), 0.99) << close << " of " << compared;
}

TEST_F(AdaptiveResolutionTest, OverlaysStayAtFullResolution) {
    // The floor grid is drawn after the upscale, into the eye's own pixels: away from the
    // painting (and its edge band) the two images are the same, byte for byte.
    const Scene s = scene("sphere");
    FrameDesc frame = bare_frame(s);
    frame.grid = true;
    const View view = look_at(s.eye, s.target, s.fovy, kW, kH);
    const GpuImage full = render_at(1.0f, frame, view);
    const GpuImage half = render_at(0.5f, frame, view);
    FrameDesc painting_only = frame;
    painting_only.grid = false;
    const GpuImage mask = render_at(1.0f, painting_only, view);
    const std::vector<int> edge = distance_to_edge(mask);
    size_t compared = 0, same = 0, grid = 0;
    for (size_t p = 0; p < edge.size(); ++p) {
        if (covered(mask, p) || edge[p] <= 3) continue;
        ++compared;
        same += std::equal(full.rgba.begin() + long(p * 4), full.rgba.begin() + long(p * 4 + 4),
                           half.rgba.begin() + long(p * 4));
        grid += full.rgba[p * 4 + 3] > 0;
    }
    ASSERT_GT(grid, 200u);  // the grid is in view
    EXPECT_EQ(same, compared);
}

TEST_F(AdaptiveResolutionTest, StepsItsScaleFromMeasuredFrameTimes) {
    // No assertion on a time: a budget no frame can meet (a nanosecond) and one every frame
    // meets (an hour) only depend on the GPU time being measured at all.
    const Scene s = scene("sphere");
    const FrameDesc frame = bare_frame(s);
    const View view = look_at(s.eye, s.target, s.fovy, 32, 24);
    ResolutionPolicy p;
    p.adapt = true;
    p.budget_ms = 1e-6;
    renderer_->set_resolution_policy(p);
    for (int f = 0; f < 20 && renderer_->resolution_scale() > ResolutionController::kMinScale; ++f)
        render(frame, view);
    EXPECT_EQ(renderer_->resolution_scale(), ResolutionController::kMinScale);
    EXPECT_GT(renderer_->last_gpu_ms(), 0.0);

    p.budget_ms = 3.6e6;
    renderer_->set_resolution_policy(p);
    EXPECT_EQ(renderer_->resolution_scale(), 1.0f);  // adapting starts at the pinned scale, 1
    p.pinned = ResolutionController::kMinScale;
    renderer_->set_resolution_policy(p);
    for (int f = 0; f < 3 * ResolutionController::kGrowAfter; ++f) render(frame, view);
    EXPECT_GT(renderer_->resolution_scale(), ResolutionController::kMinScale);
}

}  // namespace
}  // namespace pv::render::test
