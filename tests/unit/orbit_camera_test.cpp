// orbit_camera_test.cpp — the desktop camera (src/input/orbit_camera.cpp) against references that
// do not share its maths: the angles' meaning written as glm rotations, glm::lookAt's inverse,
// and glm::project / glm::unProject (in double) for where a world point lands on the screen.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/input/orbit_camera.h"

namespace pv::input {
namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::vec2 kViewport{800.0f, 600.0f};

void expect_near(glm::dvec3 got, glm::dvec3 want, double tolerance, const char* what) {
    EXPECT_NEAR(got.x, want.x, tolerance) << what;
    EXPECT_NEAR(got.y, want.y, tolerance) << what;
    EXPECT_NEAR(got.z, want.z, tolerance) << what;
}

// The camera's matrices in double, so the reference projection adds no error of its own.
struct Reference {
    glm::dmat4 view, projection;
    glm::dvec4 viewport;
    explicit Reference(const OrbitCamera& camera, glm::vec2 size = kViewport)
        : view(camera.view()),
          projection(camera.projection(size.x / size.y)),
          viewport(0.0, 0.0, size.x, size.y) {}

    // Where a world point lands, in pixels with a top-left origin (glm's window has its origin at
    // the bottom left).
    glm::dvec2 pixel_of(glm::dvec3 world) const {
        const glm::dvec3 w = glm::project(world, view, projection, viewport);
        return {w.x, viewport.w - w.y};
    }
    // The world point under a top-left pixel position at window depth `depth`.
    glm::dvec3 world_at(glm::dvec2 pixel, double depth) const {
        return glm::unProject(glm::dvec3(pixel.x, viewport.w - pixel.y, depth), view, projection, viewport);
    }
    double depth_of(glm::dvec3 world) const { return glm::project(world, view, projection, viewport).z; }
};

// The camera's orientation from the header's words alone: yaw about +y, then pitch about the
// camera's x axis (positive looks up).
glm::dquat expected_orientation(double yaw, double pitch) {
    return glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0));
}

OrbitCamera camera_at(glm::vec3 target, float distance, float yaw, float pitch) {
    OrbitCamera camera;
    camera.set(target, distance, yaw, pitch);
    return camera;
}

const std::array<glm::vec2, 6> kAngles{
    {{0.0f, 0.0f}, {0.7f, 0.3f}, {-2.1f, -0.9f}, {3.0f, 1.2f}, {1.5707963f, 0.0f}, {-0.4f, -1.5f}}};

TEST(OrbitCamera, YawAndPitchZeroLookAlongMinusZ) {
    const OrbitCamera camera = camera_at({1.0f, 2.0f, 3.0f}, 4.0f, 0.0f, 0.0f);
    expect_near(camera.forward(), {0, 0, -1}, 1e-6, "forward");
    expect_near(camera.right(), {1, 0, 0}, 1e-6, "right");
    expect_near(camera.up(), {0, 1, 0}, 1e-6, "up");
    expect_near(camera.eye(), {1, 2, 7}, 1e-6, "eye = target + distance * (0, 0, 1)");
}

TEST(OrbitCamera, QuarterYawLooksAlongMinusX) {
    // Counter-clockwise about +y seen from above: -z turns onto -x.
    const OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, float(kPi / 2), 0.0f);
    expect_near(camera.forward(), {-1, 0, 0}, 1e-6, "forward");
    expect_near(camera.eye(), {2, 0, 0}, 1e-6, "eye");
}

TEST(OrbitCamera, PositivePitchLooksUp) {
    const OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.0f, 0.5f);
    expect_near(camera.forward(), {0, std::sin(0.5), -std::cos(0.5)}, 1e-6, "forward");
    EXPECT_LT(camera.eye().y, 0.0f) << "looking up, the eye is below the target";
}

TEST(OrbitCamera, BasisMatchesTheAnglesAndIsOrthonormal) {
    for (const glm::vec2 a : kAngles) {
        SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y);
        const OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
        const glm::dquat q = expected_orientation(a.x, a.y);
        expect_near(camera.forward(), q * glm::dvec3(0, 0, -1), 1e-5, "forward");
        expect_near(camera.up(), q * glm::dvec3(0, 1, 0), 1e-5, "up");
        expect_near(camera.right(), q * glm::dvec3(1, 0, 0), 1e-5, "right");
        EXPECT_NEAR(glm::length(camera.forward()), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::length(camera.up()), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::length(camera.right()), 1.0f, 1e-6f);
    }
}

TEST(OrbitCamera, PoseRotatesTheCameraAxesOntoTheBasis) {
    for (const glm::vec2 a : kAngles) {
        SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y);
        const OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
        const Pose pose = camera.pose();
        const glm::dquat q = expected_orientation(a.x, a.y);
        const glm::dquat got(pose.orientation);
        expect_near(got * glm::dvec3(0, 0, -1), q * glm::dvec3(0, 0, -1), 1e-5, "(0,0,-1) onto forward");
        expect_near(got * glm::dvec3(0, 1, 0), q * glm::dvec3(0, 1, 0), 1e-5, "(0,1,0) onto up");
        expect_near(got * glm::dvec3(0, 0, -1), camera.forward(), 1e-5, "(0,0,-1) onto forward()");
        expect_near(got * glm::dvec3(0, 1, 0), camera.up(), 1e-5, "(0,1,0) onto up()");
        expect_near(pose.position, camera.eye(), 1e-5, "position is the eye");
        EXPECT_NEAR(glm::length(got), 1.0, 1e-5);
    }
}

TEST(OrbitCamera, ViewIsTheInverseOfThePose) {
    for (const glm::vec2 a : kAngles) {
        SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y);
        const OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
        const glm::dmat4 want = glm::inverse(glm::dmat4(to_matrix(camera.pose())));
        const glm::dmat4 got(camera.view());
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(got[c][r], want[c][r], 1e-5) << "column " << c << " row " << r;
    }
}

TEST(OrbitCamera, ViewAgreesWithLookAt) {
    const OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, 0.7f, 0.3f);
    const glm::dquat q = expected_orientation(0.7, 0.3);
    const glm::dvec3 target(0.5, -1.0, 2.0);
    const glm::dvec3 eye = target - 3.0 * (q * glm::dvec3(0, 0, -1));
    const glm::dmat4 want = glm::lookAt(eye, target, q * glm::dvec3(0, 1, 0));
    const glm::dmat4 got(camera.view());
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(got[c][r], want[c][r], 1e-5) << "column " << c << " row " << r;
}

TEST(OrbitCamera, ProjectionIsTheHeadersPerspective) {
    const OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 3.0f, 0.0f, 0.0f);
    const glm::dmat4 got(camera.projection(1.5f));
    const glm::dmat4 want = glm::perspective(0.8, 1.5, 0.01, double(camera.far_plane()));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(got[c][r], want[c][r], 1e-5) << "column " << c << " row " << r;
    EXPECT_GT(camera.far_plane(), 3.0f) << "the target must lie inside the far plane";
}

TEST(OrbitCamera, OrbitKeepsTheDistanceToTheTarget) {
    OrbitCamera camera = camera_at({1.0f, 0.5f, -2.0f}, 2.5f, 0.3f, 0.2f);
    const std::array<glm::vec2, 4> drags{{{40.0f, 0.0f}, {0.0f, -30.0f}, {-120.0f, 75.0f}, {13.0f, 200.0f}}};
    for (const glm::vec2 d : drags) {
        camera.orbit(d.x, d.y);
        EXPECT_NEAR(glm::distance(camera.eye(), glm::vec3(1.0f, 0.5f, -2.0f)), 2.5f, 1e-5f);
        expect_near(camera.target(), {1.0, 0.5, -2.0}, 0.0, "orbit does not move the target");
        EXPECT_NEAR(camera.distance(), 2.5f, 0.0f);
    }
}

TEST(OrbitCamera, OrbitTurnsWithTheMouse) {
    // Dragging right carries the painting's front to the right: the eye goes round to the left.
    OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.0f, 0.0f);
    camera.orbit(50.0f, 0.0f);
    EXPECT_LT(camera.eye().x, 0.0f);
    EXPECT_NEAR(camera.eye().y, 0.0f, 1e-6f);
    // Dragging down looks from above.
    camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.0f, 0.0f);
    camera.orbit(0.0f, 50.0f);
    EXPECT_GT(camera.eye().y, 0.0f);
    EXPECT_LT(camera.forward().y, 0.0f);
}

TEST(OrbitCamera, OrbitClampsPitchAt89Degrees) {
    const float limit = float(89.0 * kPi / 180.0);
    OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.0f, 0.0f);
    camera.orbit(0.0f, 1e5f);
    EXPECT_NEAR(camera.pitch(), -limit, 1e-3f);
    EXPECT_NEAR(camera.forward().y, -std::sin(limit), 1e-4f);
    EXPECT_NEAR(glm::distance(camera.eye(), camera.target()), 2.0f, 1e-5f);
    camera.orbit(0.0f, -1e6f);
    EXPECT_NEAR(camera.pitch(), limit, 1e-3f);
    EXPECT_NEAR(camera.forward().y, std::sin(limit), 1e-4f);
    // The view stays upright: up keeps a positive y, right stays horizontal.
    EXPECT_GT(camera.up().y, 0.0f);
    EXPECT_NEAR(camera.right().y, 0.0f, 1e-6f);
    // set() clamps too.
    EXPECT_NEAR(camera_at({}, 1.0f, 0.0f, 3.0f).pitch(), limit, 1e-3f);
    EXPECT_NEAR(camera_at({}, 1.0f, 0.0f, -3.0f).pitch(), -limit, 1e-3f);
}

TEST(OrbitCamera, PanCarriesTheTargetDepthPointWithTheCursor) {
    const std::array<glm::vec2, 3> pixels{{{400.0f, 300.0f}, {123.5f, 77.25f}, {700.0f, 510.0f}}};
    const std::array<glm::vec2, 3> drags{{{25.0f, -10.0f}, {-140.0f, 60.0f}, {3.0f, 200.0f}}};
    for (const glm::vec2 a : kAngles) {
        for (size_t i = 0; i < pixels.size(); ++i) {
            SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y << " pixel " << i);
            OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
            const Reference before(camera);
            const glm::dvec3 world = before.world_at(pixels[i], before.depth_of(glm::dvec3(camera.target())));
            camera.pan(drags[i].x, drags[i].y, kViewport.y);
            const glm::dvec2 after = Reference(camera).pixel_of(world);
            EXPECT_NEAR(after.x, pixels[i].x + drags[i].x, 1e-2);
            EXPECT_NEAR(after.y, pixels[i].y + drags[i].y, 1e-2);
            EXPECT_NEAR(camera.distance(), 3.0f, 0.0f) << "pan does not zoom";
            EXPECT_NEAR(camera.yaw(), a.x, 0.0f) << "pan does not turn";
        }
    }
}

TEST(OrbitCamera, ZoomKeepsThePointUnderTheCursor) {
    const std::array<glm::vec2, 3> cursors{{{100.0f, 80.0f}, {640.5f, 410.0f}, {5.0f, 590.0f}}};
    const std::array<float, 4> steps{1.0f, 3.0f, -2.0f, 0.5f};
    for (const glm::vec2 a : kAngles) {
        for (const glm::vec2 cursor : cursors) {
            for (const float s : steps) {
                SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y << " cursor " << cursor.x
                                                << "," << cursor.y << " steps " << s);
                OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
                const Reference before(camera);
                const glm::dvec3 world =
                    before.world_at(cursor, before.depth_of(glm::dvec3(camera.target())));
                camera.zoom(s, cursor, kViewport);
                const glm::dvec2 after = Reference(camera).pixel_of(world);
                EXPECT_NEAR(after.x, cursor.x, 2e-2);
                EXPECT_NEAR(after.y, cursor.y, 2e-2);
                EXPECT_NEAR(camera.distance(), 3.0 * std::pow(0.85, double(s)), 1e-5);
                // The eye moves straight towards (or away from) the point under the cursor.
                EXPECT_NEAR(glm::distance(glm::dvec3(camera.target()), glm::dvec3(camera.eye())),
                            camera.distance(), 1e-5);
            }
        }
    }
}

TEST(OrbitCamera, ZoomStepsMultiplyTheDistance) {
    OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.0f, 0.0f);
    camera.zoom(1.0f, 0.5f * kViewport, kViewport);
    EXPECT_NEAR(camera.distance(), 1.7f, 1e-6f);
    camera.zoom(1.0f, 0.5f * kViewport, kViewport);
    EXPECT_NEAR(camera.distance(), 1.445f, 1e-6f);
    camera.zoom(-2.0f, 0.5f * kViewport, kViewport);
    EXPECT_NEAR(camera.distance(), 2.0f, 1e-5f);
}

TEST(OrbitCamera, ZoomClampsTheDistance) {
    OrbitCamera camera = camera_at({0.0f, 0.0f, 0.0f}, 2.0f, 0.3f, 0.1f);
    camera.zoom(1000.0f, {200.0f, 150.0f}, kViewport);
    EXPECT_FLOAT_EQ(camera.distance(), 0.02f);
    EXPECT_TRUE(std::isfinite(camera.target().x) && std::isfinite(camera.target().y) &&
                std::isfinite(camera.target().z));
    camera.zoom(-1000.0f, {200.0f, 150.0f}, kViewport);
    EXPECT_FLOAT_EQ(camera.distance(), 500.0f);
    EXPECT_TRUE(std::isfinite(camera.target().x) && std::isfinite(camera.target().y) &&
                std::isfinite(camera.target().z));
}

TEST(OrbitCamera, ClampedZoomStillKeepsThePointUnderTheCursor) {
    OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 0.05f, 0.7f, 0.3f);
    const glm::vec2 cursor{620.0f, 130.0f};
    const Reference before(camera);
    const glm::dvec3 world = before.world_at(cursor, before.depth_of(glm::dvec3(camera.target())));
    camera.zoom(40.0f, cursor, kViewport);  // 0.05 * 0.85^40 is far below the 2 cm floor
    EXPECT_FLOAT_EQ(camera.distance(), 0.02f);
    const glm::dvec2 after = Reference(camera).pixel_of(world);
    EXPECT_NEAR(after.x, cursor.x, 5e-2);
    EXPECT_NEAR(after.y, cursor.y, 5e-2);
}

TEST(OrbitCamera, ZoomAtTheViewportCentreKeepsTheTarget) {
    for (const glm::vec2 a : kAngles) {
        SCOPED_TRACE(testing::Message() << "yaw " << a.x << " pitch " << a.y);
        OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
        camera.zoom(2.0f, 0.5f * kViewport, kViewport);
        expect_near(camera.target(), {0.5, -1.0, 2.0}, 1e-5, "target");
        EXPECT_NEAR(camera.distance(), 3.0 * 0.85 * 0.85, 1e-5);
        expect_near(camera.forward(), expected_orientation(a.x, a.y) * glm::dvec3(0, 0, -1), 1e-5,
                    "direction kept");
    }
}

TEST(OrbitCamera, FrameFitsTheBoxInTheViewport) {
    const glm::vec3 box_min{-0.3f, 1.0f, -2.5f}, box_max{0.9f, 1.4f, -1.0f};
    const glm::dvec3 centre = 0.5 * (glm::dvec3(box_min) + glm::dvec3(box_max));
    const double radius = 0.5 * glm::distance(glm::dvec3(box_min), glm::dvec3(box_max));
    const std::array<glm::vec2, 3> viewports{{{800.0f, 600.0f}, {1600.0f, 400.0f}, {300.0f, 900.0f}}};
    for (const glm::vec2 viewport : viewports) {
        for (const glm::vec2 a : kAngles) {
            SCOPED_TRACE(testing::Message() << "viewport " << viewport.x << "x" << viewport.y << " yaw "
                                            << a.x << " pitch " << a.y);
            OrbitCamera camera = camera_at({5.0f, 5.0f, 5.0f}, 40.0f, a.x, a.y);
            camera.frame(box_min, box_max, viewport.x / viewport.y);
            expect_near(camera.target(), centre, 1e-5, "the target is the box's centre");
            expect_near(camera.forward(), expected_orientation(a.x, a.y) * glm::dvec3(0, 0, -1), 1e-5,
                        "the direction is kept");
            const Reference reference(camera, viewport);
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 p(corner & 1 ? box_max.x : box_min.x, corner & 2 ? box_max.y : box_min.y,
                                   corner & 4 ? box_max.z : box_min.z);
                const glm::dvec3 w =
                    glm::project(p, reference.view, reference.projection, reference.viewport);
                EXPECT_GE(w.x, 0.0) << "corner " << corner;
                EXPECT_LE(w.x, viewport.x) << "corner " << corner;
                EXPECT_GE(w.y, 0.0) << "corner " << corner;
                EXPECT_LE(w.y, viewport.y) << "corner " << corner;
                EXPECT_GT(w.z, 0.0) << "corner " << corner << " behind the near plane";
                EXPECT_LT(w.z, 1.0) << "corner " << corner << " beyond the far plane";
            }
            // The bounding sphere fits both fields of view, with room to spare but not much more
            // than the margin asks: its angular radius is at most the narrower half field.
            const double half_y = 0.4;
            const double half_x = std::atan(std::tan(half_y) * double(viewport.x / viewport.y));
            const double narrower = std::min(half_x, half_y);
            const double angular_radius = std::asin(radius / double(camera.distance()));
            EXPECT_LT(angular_radius, narrower);
            EXPECT_GT(angular_radius, narrower / (1.15 * 1.1)) << "framed far looser than the margin";
        }
    }
}

TEST(OrbitCamera, FrameOfAPointStaysOutsideTheMinimumDistance) {
    OrbitCamera camera = camera_at({}, 3.0f, 0.0f, 0.0f);
    camera.frame({1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, 1.0f);
    expect_near(camera.target(), {1, 1, 1}, 1e-6, "target");
    EXPECT_GE(camera.distance(), OrbitCamera::kMinDistance);
    EXPECT_TRUE(std::isfinite(camera.distance()));
}

// A point is on a ray when it lies along the direction from the origin, in front of it.
void expect_on_ray(const CameraRay& ray, glm::dvec3 point, double tolerance) {
    const glm::dvec3 o(ray.origin), d(ray.direction);
    const double t = glm::dot(point - o, d);
    EXPECT_GT(t, 0.0) << "the point is behind the ray's origin";
    EXPECT_NEAR(glm::distance(o + t * d, point), 0.0, tolerance);
}

TEST(OrbitCamera, RayPassesThroughTheUnprojectedPixel) {
    const std::array<glm::vec2, 5> cursors{
        {{0.5f, 0.5f}, {400.0f, 300.0f}, {799.5f, 599.5f}, {12.25f, 480.75f}, {650.0f, 33.0f}}};
    for (const glm::vec2 a : kAngles) {
        const OrbitCamera camera = camera_at({0.5f, -1.0f, 2.0f}, 3.0f, a.x, a.y);
        const Reference reference(camera);
        for (const glm::vec2 cursor : cursors) {
            SCOPED_TRACE(testing::Message()
                         << "yaw " << a.x << " pitch " << a.y << " cursor " << cursor.x << "," << cursor.y);
            const CameraRay ray = camera.ray(cursor, kViewport);
            expect_near(ray.origin, camera.eye(), 1e-5, "the ray starts at the eye");
            EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-5f);
            // Two points along the pixel's line of sight: at the target's depth and far away.
            expect_on_ray(ray, reference.world_at(cursor, reference.depth_of(glm::dvec3(camera.target()))),
                          1e-4);
            expect_on_ray(ray, reference.world_at(cursor, 0.9999), 1e-3);
        }
    }
}

TEST(OrbitCamera, RayCornersAreTheFrustumEdges) {
    // Continuous pixel coordinates: (0, 0) is the viewport's top-left corner, not a pixel centre.
    const OrbitCamera camera = camera_at({}, 2.0f, 0.0f, 0.0f);
    const double t = std::tan(0.4), aspect = 800.0 / 600.0;
    expect_near(camera.ray({0.0f, 0.0f}, kViewport).direction, glm::normalize(glm::dvec3(-t * aspect, t, -1)),
                1e-5, "top left");
    expect_near(camera.ray({800.0f, 600.0f}, kViewport).direction,
                glm::normalize(glm::dvec3(t * aspect, -t, -1)), 1e-5, "bottom right");
    expect_near(camera.ray({400.0f, 300.0f}, kViewport).direction, {0, 0, -1}, 1e-6, "centre");
    // The first pixel's centre is half a pixel in from the corner.
    const double px = 2.0 * t / 600.0;
    expect_near(camera.ray({0.5f, 0.5f}, kViewport).direction,
                glm::normalize(glm::dvec3(-t * aspect + 0.5 * px, t - 0.5 * px, -1)), 1e-5,
                "first pixel centre");
}

}  // namespace
}  // namespace pv::input
