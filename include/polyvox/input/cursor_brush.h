// cursor_brush.h — where the desktop brush's tip goes for a cursor position: on the painted
// surface under the cursor, found in the depth the renderer wrote for the layers alone, or on a
// painting plane facing the camera where nothing is under the cursor.
//
// The rule (docs/desktop.md): `paint`, `remove`, `smooth` and any other tool put the tip's centre
// on the surface. `add` puts it half the tip's radius out along the surface normal, so one dab
// raises a bead 1.5 radii high that still joins the surface across 1.7 radii. During a stroke
// the surface is the one at the stroke's press (the depth is kept from then), so `add` does not
// climb towards the camera on its own paint and `remove` does not dig a tunnel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/input/orbit_camera.h"

namespace pv::input {

// Window depth (0 near .. 1 far, 1 where nothing was drawn) of a rectangle of the viewport, rows
// bottom-up as OpenGL reads them; x0, y0 in the viewport's GL pixels (bottom-left origin).
struct DepthImage {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<float> depth;  // width * height
    bool contains(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + width && y < y0 + height; }
    float at(int x, int y) const { return depth[size_t(y - y0) * size_t(width) + size_t(x - x0)]; }
};

struct SurfacePoint {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit, facing the camera
};

// The surface point seen at `cursor` (pixels, top-left origin) of a viewport, from `depth` and
// the matrix that drew it (clip from world). Nothing there (depth 1, or outside the image):
// nullopt. The normal comes from the neighbouring depths (central differences, the nearer side
// where one side is empty); with no neighbour on an axis it is the reversed view ray.
std::optional<SurfacePoint> surface_at(const DepthImage& depth, const glm::mat4& clip_from_world,
                                       glm::vec2 cursor, glm::vec2 viewport);

// How far out along the normal a tool's tip centre sits, as a share of the tip's radius.
float surface_offset_share(const std::string& tool);

// Where the ray meets the plane through `point` with normal `normal`; nullopt when it runs
// parallel to it or the plane is behind.
std::optional<glm::vec3> ray_plane(const CameraRay& ray, glm::vec3 point, glm::vec3 normal);

struct TipPlacement {
    glm::vec3 position{0.0f};
    bool on_surface = false;  // false: on the painting plane
};

// The tip for a cursor ray: on `surface` (offset by the tool's rule) when there is one, else on
// the painting plane through `plane_point` facing `camera_forward`; nullopt when neither (the
// plane is behind the camera).
std::optional<TipPlacement> place_tip(const std::optional<SurfacePoint>& surface, const CameraRay& ray,
                                      const std::string& tool, float tip_radius, glm::vec3 plane_point,
                                      glm::vec3 camera_forward);

}  // namespace pv::input
