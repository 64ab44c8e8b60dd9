// mesh_import.h — a triangle mesh (OBJ, PLY, STL, glTF 2) voxelised into a new layer, so artists
// can start from a reference: solid inside (even-odd along z), colours from the vertex colours or
// the material's diffuse colour, surface voxels given the mesh's normal so the import renders
// smooth. The layer is fitted to the mesh: its longest side spans 2^depth - 2 voxels, one voxel of
// margin all round. Meshes are untrusted input: every limit below is checked before the time or
// memory it bounds is spent, and every refusal is a MeshImportError naming the file (docs/export.md).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {

class MeshImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// ---- Limits -------------------------------------------------------------------------------

// The mesh file, and each file it refers to (an OBJ's .mtl, a glTF's .bin), at most.
inline constexpr uint64_t kMaxMeshFileBytes = 256ull << 20;
// Triangles after polygons are split into fans, counting every instance a node tree makes.
inline constexpr uint64_t kMaxImportTriangles = 1ull << 24;
// Crossings of triangles with the columns of voxel centres (8 bytes each while voxelising).
inline constexpr uint64_t kMaxImportCrossings = 1ull << 25;
// Voxel rows the triangles span, summed: the rasteriser's work beyond the crossings themselves.
inline constexpr uint64_t kMaxImportRows = 1ull << 28;
// Nodes of the finished tree (48 bytes each): 768 MiB.
inline constexpr uint64_t kMaxImportNodes = 1ull << 24;
// Vertex coordinates, in the mesh's units (metres): beyond this float arithmetic on the bounds
// and voxel positions loses all precision or overflows.
inline constexpr double kMaxMeshCoordinate = 1e9;
// The smallest longest side a mesh may have.
inline constexpr double kMinMeshExtent = 1e-9;
// The layer depths an import makes (the CLI's --depth range): depth 1 would be 0 voxels across.
inline constexpr uint32_t kMinImportDepth = 2;
inline constexpr uint32_t kMaxImportDepth = 12;

// ---- Import -------------------------------------------------------------------------------

// What a long import is doing: `stage` ("reading", "rasterising", "building") and how far it is
// through that stage (0..1). Called often; the caller decides how often to print.
using ImportProgress = std::function<void(std::string_view stage, double done)>;

struct ImportOptions {
    uint32_t depth = 8;                     // the new layer's depth (kMinImportDepth..kMaxImportDepth)
    std::string name;                       // the layer's name; empty: the file's stem
    glm::vec4 colour{0.8f, 0.8f, 0.8f, 1};  // where the mesh has no colour
    ImportProgress progress;                // optional
};

struct ImportedLayer {
    SceneLayer layer;     // compacted, ready for a SceneData
    uint64_t voxels = 0;  // filled leaf voxels
    size_t triangles = 0;
};

// Triangles as three positions (metres, world) and three colours each.
ImportedLayer voxelise_triangles(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec4>& colours, const ImportOptions& options);

// The extensions voxelise_mesh_file reads, lower case with the dot: ".obj", ".ply", ".stl",
// ".glb", ".gltf". Other formats Assimp knows are refused: each reader is attack surface, and
// these are the ones the importer checks and fuzzes.
const std::vector<std::string>& mesh_import_extensions();

// Reads the file (a regular file of at most kMaxMeshFileBytes, read whole before parsing) and
// the files it refers to beside it, checks its header's sizes and counts, parses it with Assimp
// (validated, no other post-processing), splits polygons into fans, applies the node transforms
// and voxelises every mesh.
ImportedLayer voxelise_mesh_file(const std::string& path, const ImportOptions& options);

// The same for a file's bytes already in memory; `name` gives the format (its extension) and the
// name in messages. Files it refers to are not read. For the fuzzer and tests.
ImportedLayer voxelise_mesh_bytes(std::string_view bytes, const std::string& name,
                                  const ImportOptions& options);

}  // namespace pv::interchange
