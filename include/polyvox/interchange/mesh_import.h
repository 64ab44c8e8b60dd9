// mesh_import.h — a triangle mesh (OBJ, glTF, PLY, anything Assimp reads) voxelised into a new
// layer, so artists can start from a reference: solid inside (even-odd along z), colours from
// the vertex colours or the material's diffuse colour, surface voxels given the mesh's normal so
// the import renders smooth. The layer is fitted to the mesh: its longest side spans 2^depth - 2
// voxels, one voxel of margin all round.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {

class MeshImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImportOptions {
    uint32_t depth = 8;                     // the new layer's depth (PV_MIN_DEPTH..PV_MAX_DEPTH)
    std::string name;                       // the layer's name; empty: the file's stem
    glm::vec4 colour{0.8f, 0.8f, 0.8f, 1};  // where the mesh has no colour
};

struct ImportedLayer {
    SceneLayer layer;     // compacted, ready for a SceneData
    uint64_t voxels = 0;  // filled leaf voxels
    size_t triangles = 0;
};

// Triangles as three positions (metres, world) and three colours each.
ImportedLayer voxelise_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec4>& colours, const ImportOptions& options);
// Reads the file with Assimp (triangulated, every mesh of the scene with its node transforms).
ImportedLayer voxelise_mesh_file(const std::string& path, const ImportOptions& options);

}  // namespace pv::interchange
