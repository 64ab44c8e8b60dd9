#include "polyvox/xr/xr_math.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace {

void expect_near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(XrMath, QuaternionComponentOrderIsConverted) {
    // 90 degrees about +y: OpenXR (x, y, z, w) = (0, s, 0, c).
    const float s = std::sqrt(0.5f);
    const glm::quat q = pv::xr::to_glm(XrQuaternionf{0.0f, s, 0.0f, s});
    EXPECT_NEAR(q.w, s, 1e-6f);
    EXPECT_NEAR(q.y, s, 1e-6f);
    // OpenXR forward (-z) turned 90 degrees left about +y points along -x.
    expect_near(q * glm::vec3(0, 0, -1), {-1, 0, 0});
}

TEST(XrMath, StagePosesAreWorldPoses) {
    XrPosef p{};
    p.orientation = {0.0f, 0.0f, 0.0f, 1.0f};
    p.position = {0.1f, 1.5f, -0.3f};
    const pv::input::Pose w = pv::xr::to_world(pv::xr::world_from_space(true, 1.6f), p);
    expect_near(w.position, {0.1f, 1.5f, -0.3f});
}

TEST(XrMath, LocalSpaceIsLiftedByTheFloorOffset) {
    XrPosef p{};
    p.orientation = {0.0f, 0.0f, 0.0f, 1.0f};
    p.position = {0.0f, 0.0f, 0.0f};  // LOCAL's origin: where the head started
    const pv::input::Pose w = pv::xr::to_world(pv::xr::world_from_space(false, 1.6f), p);
    expect_near(w.position, {0.0f, 1.6f, 0.0f});
}

TEST(XrMath, ZeroQuaternionBecomesIdentityNotNaN) {
    XrPosef p{};  // all zero, as an untracked location may be
    const pv::input::Pose w = pv::xr::to_world(glm::mat4(1.0f), p);
    EXPECT_FLOAT_EQ(w.orientation.w, 1.0f);
}

TEST(XrMath, RoundTripThroughXrPose) {
    pv::input::Pose a;
    a.position = {1.0f, 2.0f, 3.0f};
    a.orientation = glm::normalize(glm::quat(0.9f, 0.1f, 0.3f, -0.2f));
    const pv::input::Pose b = pv::xr::to_world(glm::mat4(1.0f), pv::xr::to_xr(a));
    expect_near(b.position, a.position);
    EXPECT_NEAR(std::fabs(glm::dot(a.orientation, b.orientation)), 1.0f, 1e-6f);
}

TEST(XrMath, SymmetricFovMatchesGlmPerspective) {
    const float half = glm::radians(45.0f);
    const XrFovf fov{-half, half, half, -half};  // left, right, up, down
    const glm::mat4 a = pv::xr::projection_from_fov(fov, 0.05f, 100.0f);
    const glm::mat4 b = glm::perspective(2.0f * half, 1.0f, 0.05f, 100.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-5f) << c << "," << r;
}

TEST(XrMath, AsymmetricFovPutsTheFrustumEdgesAtTheClipEdges) {
    const XrFovf fov{-0.9f, 0.6f, 0.7f, -0.8f};
    const glm::mat4 p = pv::xr::projection_from_fov(fov, 0.1f, 50.0f);
    // A point on the left edge of the frustum at depth 2 lands on clip x = -1, the top edge on y = +1.
    const glm::vec4 left = p * glm::vec4(-2.0f * std::tan(0.9f), 0.0f, -2.0f, 1.0f);
    const glm::vec4 up = p * glm::vec4(0.0f, 2.0f * std::tan(0.7f), -2.0f, 1.0f);
    EXPECT_NEAR(left.x / left.w, -1.0f, 1e-5f);
    EXPECT_NEAR(up.y / up.w, 1.0f, 1e-5f);
    // Near and far planes map to -1 and +1.
    const glm::vec4 n = p * glm::vec4(0, 0, -0.1f, 1), f = p * glm::vec4(0, 0, -50.0f, 1);
    EXPECT_NEAR(n.z / n.w, -1.0f, 1e-5f);
    EXPECT_NEAR(f.z / f.w, 1.0f, 1e-4f);
}

TEST(XrMath, PoseValidNeedsBothBits) {
    EXPECT_TRUE(
        pv::xr::pose_valid(XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT));
    EXPECT_FALSE(pv::xr::pose_valid(XR_SPACE_LOCATION_ORIENTATION_VALID_BIT));
    EXPECT_FALSE(
        pv::xr::pose_valid(XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT));
    EXPECT_FALSE(pv::xr::pose_valid(0));
}

}  // namespace
