// mesh_import_voxeliser.h — triangles into an octree, in memory proportional to the surface.
//
// The triangles are visited a few times (bounds, open edges, then crossings counted, then
// crossings stored), never copied. Each column of voxel centres along z keeps its crossings,
// sorted, as runs of filled voxels (by the fill rule), so a column costs a few bytes per crossing,
// not a byte per voxel; beside them, each triangle's crossings with the lines of voxel centres
// along its dominant axis keep its plane for the surface voxels near. The tree is then built top
// down, breadth first: a cube that the runs show to be empty, or filled with one colour and away
// from the surface, becomes one node at once, so the work and the nodes follow the surface (and
// the boundaries between colours) and the interior is never enumerated. Every limit
// (mesh_import.h) is checked before the memory it bounds is taken.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "polyvox/interchange/mesh_import.h"

namespace pv::interchange::detail {

struct Texture;  // mesh_import_texture.h

struct Triangle {
    glm::vec3 p[3];  // world metres
    glm::vec4 c[3];  // RGBA 0..1, sRGB-encoded as painted (core/srgb.h)
    // A base-colour texture: when set, a crossing's colour is the texel at the
    // interpolated uv times the interpolated c[] (textured_colour, mesh_import_texture.h).
    glm::vec2 uv[3]{};
    const Texture* texture = nullptr;
};

// A triangle soup visited on demand: calls `emit` for every triangle, in the same order each time.
class TriangleSource {
public:
    virtual ~TriangleSource() = default;
    virtual void visit(const std::function<void(const Triangle&)>& emit) const = 0;
};

// Voxelises the triangles of `source` (see mesh_import.h for the rules). `release` is called once
// the triangles are no longer needed, before the tree is built, so the caller can free them.
// Throws MeshImportError (without a file name; the caller adds it).
ImportedLayer voxelise(const TriangleSource& source, const ImportOptions& options,
                       const std::function<void()>& release = {});

// The suggestion of a refusal: "use --depth N or less" for the largest N at which `count` things
// measured at `depth` (growing with the square of the voxels across) stay within `limit`.
std::string depth_advice(double count, uint32_t depth, double limit);

}  // namespace pv::interchange::detail
