// mesh_simplify.h — fewer triangles for an exported mesh (meshoptimizer's edge-collapse
// simplifier): `polyvox export --simplify RATIO` and the menu's export. Vertices are welded by
// position first, so the simplifier sees the surface's real topology; a closed mesh stays closed
// (every edge shared by two triangles: a step that would break that is retried shorter), and
// the kept vertices keep their normals and colours
// (meshoptimizer 0.18 has no attribute-aware simplification: colours are not weighed).
#pragma once

#include <cstddef>

#include "polyvox/interchange/mesh_export.h"

namespace pv::interchange {

struct SimplifyOptions {
    // The target fraction of the triangles, 0 < ratio <= 1 (--simplify); 0 asks for as few as
    // `max_error` allows. The simplifier stops short of it where the error bound says so.
    float ratio = 1.0f;
    // The largest deviation from the surface allowed, as a fraction of the mesh's extent
    // (meshoptimizer's relative error; --simplify-error): 0.02 is 6 mm on a 0.3 m ball. The
    // estimate is loose on a voxel surface: a painted 0.3 m ball needs 0.013 to reach a tenth.
    float max_error = 2e-2f;
    // > 0: the bound in metres instead of max_error.
    float max_error_m = 0.0f;
};

// File > Export's default for a layer whose voxels are `voxel_size` metres (times two per level
// a coarsened export dropped): as few triangles as a deviation of one voxel allows. The surface
// is only known to a voxel, so this loses nothing the painting holds.
inline SimplifyOptions menu_export_simplify(float voxel_size) {
    return {.ratio = 0.0f, .max_error = 0.0f, .max_error_m = voxel_size};
}

struct SimplifyReport {
    size_t triangles_before = 0, triangles_after = 0;
    double error = 0.0;  // metres: the simplifier's estimate of its largest deviation
    // True when no step toward the target left the (closed) mesh closed: the input is kept.
    bool kept_input = false;
    size_t fins_removed = 0;  // pairs of back-to-back triangles the collapses left, taken out
};

// Simplifies `mesh` in place (its vertices compacted to those still used). Throws
// MeshExportError for options outside their ranges.
SimplifyReport simplify_mesh(Mesh& mesh, const SimplifyOptions& options);

}  // namespace pv::interchange
