// The controller's laser beam on llvmpipe: its pixels lie along the analytic projection of the
// segment (and cover it), nothing is drawn past its end or before its start, the dot appears at the
// end only when it ends on a hit, it is hidden behind nearer depth, writes none, fades towards its
// end, and leaves the GL state as it found it.
//
// The oracle is a pinhole projection written here from the camera's position, axes and field of
// view, not the matrices the beam is drawn with.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/ui/laser_beam.h"

namespace pv::ui {
namespace {

using render::test::GlTest;

constexpr int kW = 320, kH = 240;
constexpr float kFovy = 1.0f;  // radians
constexpr float kNear = 0.05f, kFar = 20.0f;
const glm::vec3 kEye(0.0f, 1.5f, 1.0f);  // looking down -z, +y up

gl::EyeView eye_view() {
    gl::EyeView v;
    v.view = glm::lookAt(kEye, kEye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    v.projection = glm::perspective(kFovy, float(kW) / float(kH), kNear, kFar);
    v.width = kW;
    v.height = kH;
    return v;
}

float focal_pixels() { return 0.5f * float(kH) / std::tan(0.5f * kFovy); }

// Window pixels, x right, y up from the bottom-left (GL's rows), and the distance along the view.
struct Projected {
    glm::vec2 pixel;
    float distance;
};
Projected project(glm::vec3 p) {
    const glm::vec3 d = p - kEye;
    const float z = -d.z;
    return {{0.5f * kW + focal_pixels() * d.x / z, 0.5f * kH + focal_pixels() * d.y / z}, z};
}

// Window depth (0..1) of a point at `distance` along the view, for glm::perspective's depth range.
float window_depth(float distance) {
    const float ndc = (kFar + kNear) / (kFar - kNear) - 2.0f * kFar * kNear / ((kFar - kNear) * distance);
    return 0.5f * ndc + 0.5f;
}

float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(p - (a + t * ab));
}

struct Shot {
    std::vector<uint8_t> rgba;  // bottom-up
    std::vector<float> depth;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * kW + size_t(x)) * 4]; }
    bool lit(int x, int y) const { return at(x, y)[3] > 24; }
    bool lit_near(glm::vec2 p) const {  // the pixel under p or one beside it
        const int x0 = int(std::floor(p.x)), y0 = int(std::floor(p.y));
        for (int y = y0 - 1; y <= y0 + 1; ++y)
            for (int x = x0 - 1; x <= x0 + 1; ++x)
                if (x >= 0 && y >= 0 && x < kW && y < kH && lit(x, y)) return true;
        return false;
    }
};

struct Beam {
    glm::vec3 origin, direction;  // direction unit
    float length;
    glm::vec3 end() const { return origin + direction * length; }
};

// Across the view, from near the eye's lower left to farther on its right: 1.05 m to 1.63 m away.
const Beam kBeam{{-0.35f, 1.3f, -0.05f}, glm::normalize(glm::vec3(0.8f, 0.25f, -0.7f)), 0.9f};
const glm::vec4 kRed(1.0f, 0.15f, 0.1f, 1.0f);
constexpr float kWidth = 0.02f, kDot = 0.06f;  // 4 px and 8 px across at their distances

class UiLaserBeam : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        beam_ = std::make_unique<LaserBeam>(LaserBeamDesc{kWidth, kDot, 0.35f});
    }
    void TearDown() override {
        beam_.reset();
        GlTest::TearDown();
    }
    // cleared_depth: the window depth the target starts with (1: nothing drawn yet).
    Shot shoot(const Beam& b, bool ends_on_hit, float cleared_depth = 1.0f) const {
        gl::OffscreenTarget target(kW, kH);
        target.bind();
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(cleared_depth);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glClearDepth(1.0);
        beam_->draw(eye_view(), b.origin, b.direction, b.length, kRed, ends_on_hit);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return {target.read_rgba(), target.read_depth()};
    }
    // The most the beam's half width can project to, plus a pixel of rasterisation.
    static float allowed_pixels(const Beam& b) {
        const float nearest = std::min(project(b.origin).distance, project(b.end()).distance);
        return 0.5f * kWidth * focal_pixels() / nearest + 1.0f;
    }

    std::unique_ptr<LaserBeam> beam_;
};

TEST_F(UiLaserBeam, PixelsLieAlongTheProjectedSegmentAndCoverIt) {
    const Shot s = shoot(kBeam, false);
    const glm::vec2 a = project(kBeam.origin).pixel, b = project(kBeam.end()).pixel;
    ASSERT_GT(glm::length(b - a), 100.0f) << "the segment crosses much of the image";
    // Covered: every point of the segment's projection, but for the last bit, where it fades.
    int covered = 0, samples = 0;
    for (float t = 0.02f; t <= 0.9f; t += 0.01f, ++samples)
        covered += s.lit_near(project(kBeam.origin + kBeam.direction * (kBeam.length * t)).pixel);
    EXPECT_EQ(covered, samples) << "the beam has gaps";
    // Thin, and nowhere else: every lit pixel is within the projected half width of the segment,
    // which also means nothing past its end or before its start.
    const float allowed = allowed_pixels(kBeam);
    int lit = 0, stray = 0;
    float widest = 0.0f;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (!s.lit(x, y)) continue;
            ++lit;
            const float d = distance_to_segment({float(x) + 0.5f, float(y) + 0.5f}, a, b);
            widest = std::max(widest, d);
            stray += d > allowed;
        }
    EXPECT_EQ(stray, 0) << "lit pixels farther than " << allowed << " px from the segment (widest " << widest
                        << ")";
    EXPECT_GT(lit, int(glm::length(b - a)) * 2) << "a beam a few pixels wide";
    EXPECT_LT(lit, int(glm::length(b - a)) * 8) << "and no wider";
    // Past the end along the beam, and behind its start, nothing.
    const glm::vec2 along = glm::normalize(b - a);
    for (float k = allowed + 1.0f; k < 40.0f; k += 1.0f) {
        EXPECT_FALSE(s.lit_near(b + along * (k + 1.0f))) << k << " px past the end";
        EXPECT_FALSE(s.lit_near(a - along * (k + 1.0f))) << k << " px before the start";
    }
    // Solid red, premultiplied, fading: the start more opaque than the end.
    const glm::vec2 p0 = project(kBeam.origin + kBeam.direction * (0.05f * kBeam.length)).pixel;
    const glm::vec2 p1 = project(kBeam.origin + kBeam.direction * (0.95f * kBeam.length)).pixel;
    const uint8_t* start = s.at(int(p0.x), int(p0.y));
    const uint8_t* end = s.at(int(p1.x), int(p1.y));
    EXPECT_GT(start[3], 200);
    EXPECT_GT(start[0], 200);
    EXPECT_LT(start[1], 60);
    EXPECT_LT(end[3], start[3] * 6 / 10) << "fades towards its end";
    EXPECT_GT(end[3], 24) << "but is still seen there";
}

TEST_F(UiLaserBeam, TheDotIsDrawnAtTheEndOnlyWhenItHits) {
    const Shot miss = shoot(kBeam, false), hit = shoot(kBeam, true);
    const Projected end = project(kBeam.end());
    const float dot_pixels = kDot * focal_pixels() / end.distance;
    ASSERT_GT(dot_pixels, 6.0f);
    // Around the end, beyond the beam's width but inside the dot: lit with the dot, empty without.
    int with = 0, without = 0, ring = 0;
    for (int k = 0; k < 16; ++k) {
        const float angle = float(k) * 6.2831853f / 16.0f;
        const glm::vec2 p = end.pixel + 0.7f * dot_pixels * glm::vec2(std::cos(angle), std::sin(angle));
        const glm::vec2 a = project(kBeam.origin).pixel;
        if (distance_to_segment(p, a, end.pixel) < allowed_pixels(kBeam) + 1.5f) continue;  // on the beam
        ++ring;
        with += hit.lit(int(p.x), int(p.y));
        without += miss.lit(int(p.x), int(p.y));
    }
    ASSERT_GE(ring, 8);
    EXPECT_EQ(with, ring) << "the dot fills a disc about the end";
    EXPECT_EQ(without, 0);
    // And nothing of it beyond its radius.
    for (int k = 0; k < 16; ++k) {
        const float angle = float(k) * 6.2831853f / 16.0f;
        const glm::vec2 p = end.pixel + (dot_pixels + 3.0f) * glm::vec2(std::cos(angle), std::sin(angle));
        if (distance_to_segment(p, project(kBeam.origin).pixel, end.pixel) < allowed_pixels(kBeam) + 1.5f)
            continue;
        EXPECT_FALSE(hit.lit(int(p.x), int(p.y))) << "outside the dot at angle " << angle;
    }
}

TEST_F(UiLaserBeam, NearerDepthHidesItAndItWritesNone) {
    // The depth buffer as if a wall stood 1.4 m in front of the eye: the beam runs from 1.05 m to
    // 1.63 m away, so the part beyond 1.4 m is behind it.
    const float wall = window_depth(1.4f);
    const Shot s = shoot(kBeam, true, wall);
    int front = 0, front_lit = 0, behind = 0, behind_lit = 0;
    for (float t = 0.02f; t <= 0.98f; t += 0.01f) {
        const Projected p = project(kBeam.origin + kBeam.direction * (kBeam.length * t));
        if (std::fabs(p.distance - 1.4f) < 0.05f) continue;  // where it meets the wall
        const bool lit = s.lit(int(p.pixel.x), int(p.pixel.y));
        if (p.distance < 1.4f) {
            ++front;
            front_lit += lit;
        } else {
            ++behind;
            behind_lit += lit;
        }
    }
    ASSERT_GT(front, 20);
    ASSERT_GT(behind, 20);
    EXPECT_EQ(front_lit, front) << "in front of the wall it is seen";
    EXPECT_EQ(behind_lit, 0) << "behind the wall it is hidden, and so is its dot";
    for (float d : s.depth) ASSERT_EQ(d, wall) << "the beam writes no depth";
}

TEST_F(UiLaserBeam, NothingForAnEmptySegmentAndTheGlStateIsRestored) {
    gl::OffscreenTarget target(kW, kH);
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glViewport(3, 4, 50, 60);
    beam_->draw(eye_view(), kBeam.origin, kBeam.direction, 0.0f, kRed, true);
    beam_->draw(eye_view(), kBeam.origin, glm::vec3(0.0f), 1.0f, kRed, true);
    std::vector<uint8_t> rgba = target.read_rgba();
    EXPECT_TRUE(std::all_of(rgba.begin(), rgba.end(), [](uint8_t c) { return c == 0; }));

    beam_->draw(eye_view(), kBeam.origin, kBeam.direction * 3.0f, kBeam.length, kRed, true);  // not unit
    GLint depth_func = 0, viewport[4] = {};
    GLboolean depth_mask = GL_FALSE;
    glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(depth_func, GL_GEQUAL);
    EXPECT_EQ(depth_mask, GL_TRUE);
    EXPECT_EQ(viewport[0], 3);
    EXPECT_EQ(viewport[3], 60);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // It drew into the view's viewport (the whole target), not the one that was set.
    rgba = target.read_rgba();
    const glm::vec2 far_end = project(kBeam.end()).pixel;
    EXPECT_GT(rgba[(size_t(far_end.y) * kW + size_t(far_end.x)) * 4 + 3], 0);
}

}  // namespace
}  // namespace pv::ui
