// cursor_brush_test.cpp — the desktop brush's tip placement (src/input/cursor_brush.cpp) against
// depth images rendered here analytically: each pixel's line of sight (from glm::unProject, in
// double) meets a sphere or a plane, and the pixel keeps the hit's window depth (glm::project's
// z) as the renderer's depth buffer would, 1 where it misses. The answers are the analytic hit
// points and normals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "polyvox/input/cursor_brush.h"

namespace pv::input {
namespace {

constexpr int kWidth = 64, kHeight = 48;
const glm::vec2 kViewport{float(kWidth), float(kHeight)};
const glm::dvec3 kEye{0.4, 0.3, 3.0};

// The matrices a desktop frame would draw with: 46 degrees, the window's near and far planes.
struct Scene {
    glm::mat4 clip_from_world;
    glm::dmat4 view, projection;
    glm::dvec4 viewport{0.0, 0.0, kWidth, kHeight};
    Scene() {
        const glm::mat4 v = glm::lookAt(glm::vec3(kEye), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
        const glm::mat4 p = glm::perspective(0.8f, kViewport.x / kViewport.y, 0.01f, 100.0f);
        clip_from_world = p * v;
        view = glm::dmat4(v);
        projection = glm::dmat4(p);
    }

    // The line of sight through a window position (bottom-left origin), from the near plane.
    struct Line {
        glm::dvec3 origin, direction;
    };
    Line line_through_window(glm::dvec2 window) const {
        const glm::dvec3 a = glm::unProject(glm::dvec3(window, 0.0), view, projection, viewport);
        const glm::dvec3 b = glm::unProject(glm::dvec3(window, 1.0), view, projection, viewport);
        return {a, glm::normalize(b - a)};
    }
    // The same through a cursor position (top-left origin).
    Line line_through_cursor(glm::vec2 cursor) const {
        return line_through_window({double(cursor.x), double(kHeight) - double(cursor.y)});
    }
    double window_depth(glm::dvec3 world) const { return glm::project(world, view, projection, viewport).z; }
};

struct Hit {
    glm::dvec3 position, normal;
};

struct Sphere {
    glm::dvec3 centre{0.1, -0.05, 0.0};
    double radius = 1.0;
    std::optional<Hit> hit(const Scene::Line& line) const {
        const glm::dvec3 oc = line.origin - centre;
        const double b = glm::dot(oc, line.direction);
        const double c = glm::dot(oc, oc) - radius * radius;
        const double disc = b * b - c;
        if (disc < 0.0) return std::nullopt;
        const double t = -b - std::sqrt(disc);
        if (t < 0.0) return std::nullopt;
        const glm::dvec3 p = line.origin + t * line.direction;
        return Hit{p, (p - centre) / radius};
    }
};

struct Plane {
    glm::dvec3 point{0.0, 0.0, -0.5};
    glm::dvec3 normal = glm::normalize(glm::dvec3(0.3, 0.5, 1.0));
    std::optional<Hit> hit(const Scene::Line& line) const {
        const double along = glm::dot(line.direction, normal);
        if (std::abs(along) < 1e-12) return std::nullopt;
        const double t = glm::dot(point - line.origin, normal) / along;
        if (t < 0.0) return std::nullopt;
        return Hit{line.origin + t * line.direction, normal};
    }
};

// The whole viewport's depth, rows bottom-up, each pixel sampled at its centre.
template <class Shape>
DepthImage render(const Scene& scene, const Shape& shape) {
    DepthImage image;
    image.width = kWidth;
    image.height = kHeight;
    image.depth.assign(size_t(kWidth) * kHeight, 1.0f);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            if (const auto h = shape.hit(scene.line_through_window({x + 0.5, y + 0.5})))
                image.depth[size_t(y) * kWidth + size_t(x)] = float(scene.window_depth(h->position));
    return image;
}

// The rectangle [x0, x0 + w) x [y0, y0 + h) of an image, as the window reads one near the cursor.
DepthImage crop(const DepthImage& full, int x0, int y0, int w, int h) {
    DepthImage image;
    image.x0 = x0;
    image.y0 = y0;
    image.width = w;
    image.height = h;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) image.depth.push_back(full.at(x, y));
    return image;
}

// The cursor at the centre of GL pixel (x, y).
glm::vec2 cursor_at_pixel(int x, int y) { return {float(x) + 0.5f, float(kHeight - 1 - y) + 0.5f}; }

// The width one pixel covers at a point's distance from the eye.
double footprint(glm::dvec3 p) { return glm::distance(p, kEye) * 2.0 * std::tan(0.4) / kHeight; }

double degrees_between(glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 /
           3.14159265358979323846;
}

bool hit_at(const DepthImage& image, int x, int y) { return image.contains(x, y) && image.at(x, y) < 1.0f; }

TEST(CursorBrush, SphereSurfaceAtPixelCentres) {
    const Scene scene;
    const Sphere sphere;
    const DepthImage image = render(scene, sphere);
    int checked = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec2 cursor = cursor_at_pixel(x, y);
            const auto want = sphere.hit(scene.line_through_cursor(cursor));
            if (!hit_at(image, x - 1, y) || !hit_at(image, x + 1, y) || !hit_at(image, x, y - 1) ||
                !hit_at(image, x, y + 1))
                continue;  // the silhouette has its own test
            ASSERT_TRUE(want.has_value());
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
            ASSERT_TRUE(got.has_value());
            EXPECT_LT(glm::distance(glm::dvec3(got->position), want->position),
                      0.05 * footprint(want->position));
            EXPECT_NEAR(glm::length(got->normal), 1.0f, 1e-5f);
            // Central differences over two pixels bend on a curved surface, more where it is seen
            // edge-on; facing the camera they are within a few degrees.
            const double facing = glm::dot(want->normal, glm::normalize(kEye - want->position));
            EXPECT_LT(degrees_between(got->normal, want->normal), facing > 0.5 ? 3.0 : 12.0)
                << "facing " << facing;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500) << "the sphere should cover much of the viewport";
}

TEST(CursorBrush, SphereSurfaceBetweenPixelCentres) {
    // The cursor anywhere in a pixel finds the surface seen in that pixel: within a pixel's
    // footprint of the exact point under the cursor.
    const Scene scene;
    const Sphere sphere;
    const DepthImage image = render(scene, sphere);
    const std::array<glm::vec2, 5> cursors{
        {{32.0f, 24.0f}, {31.2f, 20.9f}, {40.75f, 30.1f}, {25.01f, 14.99f}, {36.5f, 27.3f}}};
    for (const glm::vec2 cursor : cursors) {
        SCOPED_TRACE(testing::Message() << "cursor " << cursor.x << "," << cursor.y);
        const auto want = sphere.hit(scene.line_through_cursor(cursor));
        ASSERT_TRUE(want.has_value());
        const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
        ASSERT_TRUE(got.has_value());
        EXPECT_LT(glm::distance(glm::dvec3(got->position), want->position), footprint(want->position));
        EXPECT_LT(degrees_between(got->normal, want->normal), 5.0);
    }
}

TEST(CursorBrush, PlaneNormalIsExact) {
    const Scene scene;
    const Plane plane;
    const DepthImage image = render(scene, plane);
    for (int y = 1; y < kHeight - 1; y += 5) {
        for (int x = 1; x < kWidth - 1; x += 7) {
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            const glm::vec2 cursor = cursor_at_pixel(x, y);
            const auto want = plane.hit(scene.line_through_cursor(cursor));
            ASSERT_TRUE(want.has_value());
            const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
            ASSERT_TRUE(got.has_value());
            EXPECT_LT(glm::distance(glm::dvec3(got->position), want->position),
                      0.05 * footprint(want->position));
            EXPECT_LT(degrees_between(got->normal, want->normal), 0.5);
        }
    }
}

TEST(CursorBrush, SilhouetteNormalFacesTheCamera) {
    const Scene scene;
    const Sphere sphere;
    const DepthImage image = render(scene, sphere);
    std::array<int, 4> seen{};  // silhouette pixels with the left, right, lower, upper neighbour missing
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            if (!hit_at(image, x, y)) continue;
            const std::array<bool, 4> missing{!hit_at(image, x - 1, y), !hit_at(image, x + 1, y),
                                              !hit_at(image, x, y - 1), !hit_at(image, x, y + 1)};
            if (!(missing[0] || missing[1] || missing[2] || missing[3])) continue;
            for (int i = 0; i < 4; ++i) seen[size_t(i)] += missing[size_t(i)] ? 1 : 0;
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            const glm::vec2 cursor = cursor_at_pixel(x, y);
            const auto want = sphere.hit(scene.line_through_cursor(cursor));
            ASSERT_TRUE(want.has_value());
            const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
            ASSERT_TRUE(got.has_value());
            EXPECT_LT(glm::distance(glm::dvec3(got->position), want->position),
                      0.05 * footprint(want->position));
            EXPECT_NEAR(glm::length(got->normal), 1.0f, 1e-5f);
            EXPECT_GT(glm::dot(glm::dvec3(got->normal), kEye - glm::dvec3(got->position)), 0.0)
                << "the normal must face the camera";
        }
    }
    for (int i = 0; i < 4; ++i) EXPECT_GT(seen[size_t(i)], 3) << "side " << i;
}

TEST(CursorBrush, EmptyNeighbourUsesTheOtherSide) {
    // On a plane a one-sided difference is as exact as a central one, so a hole beside the cursor
    // must not change the normal (the reversed view ray would be some 20 degrees off here).
    const Scene scene;
    const Plane plane;
    const DepthImage full = render(scene, plane);
    const int x = 30, y = 20;
    const glm::vec2 cursor = cursor_at_pixel(x, y);
    const std::array<glm::ivec2, 4> sides{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}};
    for (const glm::ivec2 side : sides) {
        SCOPED_TRACE(testing::Message() << "empty neighbour " << side.x << "," << side.y);
        DepthImage image = full;
        image.depth[size_t(y + side.y) * kWidth + size_t(x + side.x)] = 1.0f;
        const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
        ASSERT_TRUE(got.has_value());
        EXPECT_LT(degrees_between(got->normal, plane.normal), 0.5);
    }
    const glm::dvec3 seen = plane.hit(scene.line_through_cursor(cursor))->position;
    EXPECT_GT(degrees_between(plane.normal, kEye - seen), 10.0) << "the test cannot tell the two rules apart";
}

TEST(CursorBrush, NoNeighbourOnAnAxisGivesTheReversedViewRay) {
    const Scene scene;
    // The tilted plane near the middle of the view, and a plane 5 cm in front of the eye (as
    // close as the camera's 2 cm floor lets a painting come) seen in the viewport's corners,
    // where the line of sight is furthest from the view axis.
    Plane close;
    close.normal = glm::normalize(kEye);
    close.point = kEye - 0.05 * close.normal;
    struct Case {
        Plane plane;
        int x, y;
    };
    const std::array<Case, 4> cases{
        {{Plane{}, 30, 20}, {close, 1, 1}, {close, kWidth - 2, kHeight - 2}, {close, 1, kHeight - 2}}};
    for (const Case& c : cases) {
        const DepthImage full = render(scene, c.plane);
        const glm::vec2 cursor = cursor_at_pixel(c.x, c.y);
        const Scene::Line line = scene.line_through_cursor(cursor);
        const auto want = c.plane.hit(line);
        ASSERT_TRUE(want.has_value());
        // One pixel alone, then a row of three (neighbours across but none up or down).
        for (const DepthImage& image : {crop(full, c.x, c.y, 1, 1), crop(full, c.x - 1, c.y, 3, 1)}) {
            SCOPED_TRACE(testing::Message()
                         << "pixel " << c.x << "," << c.y << " image " << image.width << "x" << image.height);
            const auto got = surface_at(image, scene.clip_from_world, cursor, kViewport);
            ASSERT_TRUE(got.has_value());
            EXPECT_LT(degrees_between(got->normal, -line.direction), 0.05);
            EXPECT_LT(glm::distance(glm::dvec3(got->position), want->position),
                      0.05 * footprint(want->position));
        }
    }
}

TEST(CursorBrush, CroppedImageGivesTheSameAnswer) {
    // The window reads only a few pixels round the cursor: x0, y0 place them in the viewport.
    const Scene scene;
    const Sphere sphere;
    const DepthImage full = render(scene, sphere);
    const int x = 37, y = 19;
    const glm::vec2 cursor = cursor_at_pixel(x, y);
    const DepthImage near_cursor = crop(full, x - 2, y - 2, 5, 5);
    const auto from_full = surface_at(full, scene.clip_from_world, cursor, kViewport);
    const auto from_crop = surface_at(near_cursor, scene.clip_from_world, cursor, kViewport);
    ASSERT_TRUE(from_full.has_value());
    ASSERT_TRUE(from_crop.has_value());
    EXPECT_EQ(from_full->position, from_crop->position);
    EXPECT_EQ(from_full->normal, from_crop->normal);
    // A cursor on the sphere but outside the rectangle read finds nothing.
    EXPECT_TRUE(full.contains(x + 4, y) && full.at(x + 4, y) < 1.0f);
    EXPECT_FALSE(
        surface_at(near_cursor, scene.clip_from_world, cursor_at_pixel(x + 4, y), kViewport).has_value());
    EXPECT_FALSE(
        surface_at(near_cursor, scene.clip_from_world, cursor_at_pixel(x, y - 3), kViewport).has_value());
}

TEST(CursorBrush, MissIsNothing) {
    const Scene scene;
    const Sphere sphere;
    const DepthImage image = render(scene, sphere);
    for (const glm::vec2 cursor : {glm::vec2(0.5f, 0.5f), glm::vec2(63.5f, 47.5f), glm::vec2(2.0f, 40.0f)}) {
        SCOPED_TRACE(testing::Message() << "cursor " << cursor.x << "," << cursor.y);
        ASSERT_FALSE(sphere.hit(scene.line_through_cursor(cursor)).has_value()) << "the test's cursor hits";
        EXPECT_FALSE(surface_at(image, scene.clip_from_world, cursor, kViewport).has_value());
    }
}

TEST(CursorBrush, CursorOutsideTheImageIsNothing) {
    const Scene scene;
    const Plane plane;  // covers the whole viewport, so only the image's edge can say no
    const DepthImage image = render(scene, plane);
    for (const glm::vec2 cursor :
         {glm::vec2(-0.5f, 10.0f), glm::vec2(-30.0f, 10.0f), glm::vec2(64.0f, 10.0f), glm::vec2(64.5f, 10.0f),
          glm::vec2(10.0f, -0.25f), glm::vec2(10.0f, 48.0f), glm::vec2(10.0f, 90.0f)}) {
        SCOPED_TRACE(testing::Message() << "cursor " << cursor.x << "," << cursor.y);
        EXPECT_FALSE(surface_at(image, scene.clip_from_world, cursor, kViewport).has_value());
    }
    EXPECT_TRUE(surface_at(image, scene.clip_from_world, {63.9f, 47.9f}, kViewport).has_value())
        << "the last pixel is inside";
    EXPECT_TRUE(surface_at(image, scene.clip_from_world, {0.0f, 0.0f}, kViewport).has_value())
        << "the first pixel is inside";
    EXPECT_FALSE(surface_at(DepthImage{}, scene.clip_from_world, {32.0f, 24.0f}, kViewport).has_value())
        << "an empty image";
}

TEST(CursorBrush, OffsetShares) {
    EXPECT_EQ(surface_offset_share("add"), 0.5f);
    for (const char* tool : {"paint", "remove", "smooth", "flatten", ""})
        EXPECT_EQ(surface_offset_share(tool), 0.0f);
}

TEST(CursorBrush, TipOnTheSurface) {
    const SurfacePoint surface{{0.2f, -0.4f, 1.0f}, glm::normalize(glm::vec3(0.0f, 0.6f, 0.8f))};
    const CameraRay ray{{0.0f, 0.0f, 5.0f}, glm::normalize(glm::vec3(0.04f, -0.08f, -0.8f))};
    const auto add = place_tip(surface, ray, "add", 0.1f, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f});
    ASSERT_TRUE(add.has_value());
    EXPECT_TRUE(add->on_surface);
    // Half the radius (0.05) out along (0, 0.6, 0.8).
    EXPECT_NEAR(add->position.x, 0.2f, 1e-6f);
    EXPECT_NEAR(add->position.y, -0.4f + 0.03f, 1e-6f);
    EXPECT_NEAR(add->position.z, 1.0f + 0.04f, 1e-6f);
    for (const char* tool : {"paint", "remove", "smooth"}) {
        SCOPED_TRACE(tool);
        const auto tip = place_tip(surface, ray, tool, 0.1f, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f});
        ASSERT_TRUE(tip.has_value());
        EXPECT_TRUE(tip->on_surface);
        EXPECT_EQ(tip->position, surface.position);
    }
}

TEST(CursorBrush, TipOnThePaintingPlaneWithoutASurface) {
    const glm::vec3 forward = glm::normalize(glm::vec3(-0.3f, -0.2f, -1.0f));
    const glm::vec3 plane_point{0.5f, 0.1f, -1.0f};
    const CameraRay ray{{1.0f, 0.5f, 2.0f}, glm::normalize(glm::vec3(-0.1f, -0.3f, -1.0f))};
    for (const char* tool : {"add", "paint"}) {
        SCOPED_TRACE(tool);
        const auto tip = place_tip(std::nullopt, ray, tool, 0.2f, plane_point, forward);
        ASSERT_TRUE(tip.has_value());
        EXPECT_FALSE(tip->on_surface);
        const glm::dvec3 p(tip->position), o(ray.origin), d(ray.direction);
        EXPECT_NEAR(glm::dot(p - glm::dvec3(plane_point), glm::dvec3(forward)), 0.0, 1e-5) << "on the plane";
        const double t = glm::dot(p - o, d);
        EXPECT_GT(t, 0.0) << "in front of the camera";
        EXPECT_NEAR(glm::distance(o + t * d, p), 0.0, 1e-5) << "on the ray";
    }
}

TEST(CursorBrush, PlaneBehindTheCameraIsNothing) {
    const glm::vec3 forward{0.0f, 0.0f, -1.0f};
    const CameraRay ray{{0.0f, 0.0f, 2.0f}, glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f))};
    EXPECT_FALSE(place_tip(std::nullopt, ray, "paint", 0.1f, {0.0f, 0.0f, 3.0f}, forward).has_value());
    EXPECT_FALSE(place_tip(std::nullopt, ray, "add", 0.1f, {5.0f, 1.0f, 2.5f}, forward).has_value());
    EXPECT_TRUE(place_tip(std::nullopt, ray, "paint", 0.1f, {0.0f, 0.0f, 1.0f}, forward).has_value());
}

TEST(CursorBrush, RayPlaneByHand) {
    const CameraRay down_z{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}};
    const auto a = ray_plane(down_z, {3.0f, 7.0f, -5.0f}, {0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(*a, glm::vec3(0.0f, 0.0f, -5.0f));
    // The normal's sign does not matter.
    const auto b = ray_plane(down_z, {3.0f, 7.0f, -5.0f}, {0.0f, 0.0f, -1.0f});
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(*b, glm::vec3(0.0f, 0.0f, -5.0f));
    // 45 degrees down from (1, 2, 3) to z = 0: three across, so (4, 2, 0).
    const CameraRay slant{{1.0f, 2.0f, 3.0f}, glm::normalize(glm::vec3(1.0f, 0.0f, -1.0f))};
    const auto c = ray_plane(slant, {-9.0f, 4.0f, 0.0f}, {0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->x, 4.0f, 1e-5f);
    EXPECT_NEAR(c->y, 2.0f, 1e-5f);
    EXPECT_NEAR(c->z, 0.0f, 1e-5f);
}

TEST(CursorBrush, RayPlaneParallelOrBehindIsNothing) {
    const CameraRay along_x{{0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    EXPECT_FALSE(ray_plane(along_x, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}).has_value()) << "parallel";
    EXPECT_FALSE(ray_plane(along_x, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}).has_value())
        << "parallel, in the plane";
    EXPECT_FALSE(ray_plane(along_x, {-2.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}).has_value()) << "behind";
}

}  // namespace
}  // namespace pv::input
