// mesh_import.h — a triangle mesh (OBJ, PLY, STL, glTF 2) voxelised into a new layer, so artists
// can start from a reference: solid inside (by winding number along z), colours from the vertex colours or
// the material's diffuse colour (and its base-colour texture), surface voxels given the mesh's
// normal so the import renders smooth. The mesh is scaled to metres and turned Y-up as asked, and
// the layer fitted to it: its longest side spans 2^depth - 2 voxels, one voxel of margin all
// round, or the voxel size is given and the depth follows. Meshes are untrusted input: every
// limit below is checked before the time or memory it bounds is spent, and every refusal is a
// MeshImportError naming the file (docs/export.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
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
// Crossings of triangles with the columns of voxel centres (12 bytes each while voxelising), and
// with the lines along each triangle's dominant axis (plane samples, 8 bytes each), together.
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
// Base-colour textures, decoded to RGBA8: one at most 16.8 M pixels (64 MiB), all of them 67 M
// (256 MiB), checked from the image's header before it is decoded; sides at most 16 384.
inline constexpr uint64_t kMaxTexturePixels = 1ull << 24;
inline constexpr uint64_t kMaxImportTexturePixels = 1ull << 26;
// --scale: a mesh unit is at least this many metres and at most its inverse.
inline constexpr double kMinImportScale = 1e-6;

// ---- Import -------------------------------------------------------------------------------

// What a long import is doing: `stage` ("reading", "rasterising", "building") and how far it is
// through that stage (0..1). Called often; the caller decides how often to print.
using ImportProgress = std::function<void(std::string_view stage, double done)>;

// Which axis of the mesh points up: PolyVox's is +y.
enum class UpAxis { kY, kZ };

// Metres per unit for --units: "mm", "cm", "m", "in"; nothing for any other name.
std::optional<double> metres_per_unit(std::string_view unit);

// The unit `polyvox import` takes a mesh file's coordinates in without --units: "mm" for STL
// (slicers and CAD read it so, and PolyVox writes it so), "m" for the rest (glTF by its
// specification; OBJ and PLY as Blender and PolyVox write them).
std::string default_mesh_unit(const std::string& path);

// Which voxels are inside (helper C): kNonZero where the winding number along z is not 0, so
// overlapping shells fill as their union; kEvenOdd between pairs of crossings (the XOR).
enum class FillRule { kNonZero, kEvenOdd };

struct ImportOptions {
    uint32_t depth = 8;                     // the new layer's depth (kMinImportDepth..kMaxImportDepth)
    std::string name;                       // the layer's name; empty: the file's stem
    glm::vec4 colour{0.8f, 0.8f, 0.8f, 1};  // where the mesh has no colour
    ImportProgress progress;                // optional
    FillRule fill = FillRule::kNonZero;     // --fill (helper C)
    // Units and axes: a mesh coordinate times `scale` is metres (--units and --scale
    // together); UpAxis::kZ turns a Z-up mesh so its +z is PolyVox's +y, a rotation about x.
    double scale = 1.0;
    UpAxis up = UpAxis::kY;
    // > 0: the voxel's size in metres, and the layer's depth the smallest that holds the mesh at
    // that size (`depth` is not used); 0: the mesh is fitted to `depth`.
    double voxel_size = 0.0;
};

struct ImportedLayer {
    SceneLayer layer;     // compacted, ready for a SceneData
    uint64_t voxels = 0;  // filled leaf voxels
    size_t triangles = 0;
    // Whether the mesh is closed (helper C): its edges whose triangles do not pair up (used by
    // one triangle, or by two wound the same way), and what to tell the user, without the file's
    // name (the open edges, and what the fill rule did with them).
    uint64_t open_edges = 0;
    std::vector<std::string> warnings;
    glm::dvec3 mesh_size{0.0};  // the mesh's bounding box in its own units and axes
    glm::dvec3 size{0.0};       // the same in metres, on PolyVox's axes (y up)
    uint32_t textures = 0;      // base-colour textures sampled into the voxels' colours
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
