#include "polyvox/input/cursor_brush.h"

#include <cmath>

namespace pv::input {
namespace {

std::optional<glm::vec3> unproject(const DepthImage& image, const glm::mat4& world_from_clip, int x, int y,
                                   glm::vec2 viewport) {
    if (!image.contains(x, y)) return std::nullopt;
    const float d = image.at(x, y);
    if (!(d < 1.0f) || !(d >= 0.0f)) return std::nullopt;
    const glm::vec4 ndc(2.0f * (float(x) + 0.5f) / viewport.x - 1.0f,
                        2.0f * (float(y) + 0.5f) / viewport.y - 1.0f, 2.0f * d - 1.0f, 1.0f);
    const glm::vec4 w = world_from_clip * ndc;
    if (!(std::abs(w.w) > 1e-12f)) return std::nullopt;
    return glm::vec3(w) / w.w;
}

// The step along one axis at the centre: the central difference, or one side's where the other
// is empty (the silhouette), or nothing.
std::optional<glm::vec3> tangent(const std::optional<glm::vec3>& minus, const glm::vec3& centre,
                                 const std::optional<glm::vec3>& plus) {
    if (minus && plus) return *plus - *minus;
    if (plus) return *plus - centre;
    if (minus) return centre - *minus;
    return std::nullopt;
}

}  // namespace

std::optional<SurfacePoint> surface_at(const DepthImage& image, const glm::mat4& clip_from_world,
                                       glm::vec2 cursor, glm::vec2 viewport) {
    if (viewport.x <= 0.0f || viewport.y <= 0.0f ||
        image.depth.size() != size_t(image.width) * size_t(image.height))
        return std::nullopt;
    const int x = int(std::floor(cursor.x));
    const int y = int(viewport.y) - 1 - int(std::floor(cursor.y));  // GL rows count from the bottom
    const glm::mat4 world_from_clip = glm::inverse(clip_from_world);
    const auto centre = unproject(image, world_from_clip, x, y, viewport);
    if (!centre) return std::nullopt;
    SurfacePoint s;
    s.position = *centre;
    // Towards the camera along this pixel's line of sight, through its point on the near plane
    // (the near plane's centre would tilt it by degrees off-axis on a surface close to the eye).
    const glm::vec4 near_h =
        world_from_clip * glm::vec4(2.0f * (float(x) + 0.5f) / viewport.x - 1.0f,
                                    2.0f * (float(y) + 0.5f) / viewport.y - 1.0f, -1.0f, 1.0f);
    const glm::vec3 near_point = glm::vec3(near_h) / near_h.w;
    const glm::vec3 to_camera = glm::normalize(near_point - *centre);
    const auto tx = tangent(unproject(image, world_from_clip, x - 1, y, viewport), *centre,
                            unproject(image, world_from_clip, x + 1, y, viewport));
    const auto ty = tangent(unproject(image, world_from_clip, x, y - 1, viewport), *centre,
                            unproject(image, world_from_clip, x, y + 1, viewport));
    s.normal = to_camera;
    if (tx && ty) {
        const glm::vec3 n = glm::cross(*tx, *ty);
        if (glm::length(n) > 1e-12f)
            s.normal = glm::normalize(n) * (glm::dot(n, to_camera) < 0.0f ? -1.0f : 1.0f);
    }
    return s;
}

float surface_offset_share(const std::string& tool) { return tool == "add" ? 0.5f : 0.0f; }

std::optional<glm::vec3> ray_plane(const CameraRay& ray, glm::vec3 point, glm::vec3 normal) {
    const float along = glm::dot(ray.direction, normal);
    if (std::abs(along) < 1e-6f) return std::nullopt;
    const float t = glm::dot(point - ray.origin, normal) / along;
    if (!(t > 0.0f)) return std::nullopt;
    return ray.origin + t * ray.direction;
}

std::optional<TipPlacement> place_tip(const std::optional<SurfacePoint>& surface, const CameraRay& ray,
                                      const std::string& tool, float tip_radius, glm::vec3 plane_point,
                                      glm::vec3 camera_forward) {
    if (surface)
        return TipPlacement{surface->position + surface->normal * (surface_offset_share(tool) * tip_radius),
                            true};
    if (const auto p = ray_plane(ray, plane_point, camera_forward)) return TipPlacement{*p, false};
    return std::nullopt;
}

}  // namespace pv::input
