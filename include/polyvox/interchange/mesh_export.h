// mesh_export.h — the painted surfaces as triangle meshes with vertex colours (docs/export.md):
// surface nets over each layer's leaf voxels, vertices placed on the stored surface planes, in
// world coordinates; written as glTF 2.0 (.glb, .gltf with its .bin), OBJ, PLY or binary STL.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/interchange/layer.h"
#include "polyvox/interchange/scene_file.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/voxel_state/surface_voxels.h"

namespace pv::interchange {

// \brief One layer's surface: an indexed triangle list, counter-clockwise seen from outside.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;  // world metres
    std::vector<glm::vec3> normals;    // unit, outward, world
    std::vector<glm::vec4> colours;    // RGBA 0..1 as painted: sRGB-encoded (core/srgb.h), alpha linear
    std::vector<uint32_t> indices;     // three per triangle
    // The layer's placement (world = origin + orientation * p): glTF gets the mesh back in this
    // frame, under a node with this transform, so an engine can still move the layer.
    glm::vec3 origin{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    uint32_t depth = 0;           // the layer's depth
    uint32_t exported_depth = 0;  // the level contoured: the finest with detail in it, or
                                  // coarser when the surface was too large (lossy)
    bool coarsened = false;       // true in the latter case
    float voxel_size = 0.0f;      // metres across a voxel of the level contoured (scene_meshes)
    size_t triangles() const { return indices.size() / 3; }
};

class MeshExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Surface nets over filled leaf voxels (any order): one vertex per voxel corner on the boundary,
// one quad (two triangles) per face between a filled and an empty voxel. A vertex starts at its
// corner and moves to the mean of its projections onto the surface planes of the filled voxels
// around it (a voxel's stored normal and offset, or, for a voxel without surface bytes, its exposed
// faces), clamped to the corner's dual cell; its colour is the mean of those voxels' colours.
// Positions are in the layer's leaf-voxel coordinates when `layer` is null, else world metres.
Mesh extract_surface(const std::vector<LeafVoxel>& voxels, const Layer* layer);
// The same over an SVO read at `surface.level()` (surface_voxels.h): only the exposed voxels are
// listed and every other voxel is looked up in the tree, so memory and time follow the surface,
// not the volume. `depth` is the layer's depth (the mesh is scaled when the level is coarser).
Mesh extract_surface(const SurfaceVoxels& surface, uint32_t depth, const Layer& layer);

// The most voxel faces scene_meshes contours in one layer (about 8 M triangles, 1 GB while it
// works). A layer whose surface is larger at full detail is contoured at the finest coarser level
// that fits, and its mesh says so (exported_depth < depth).
inline constexpr uint64_t kMaxExportFaces = uint64_t{1} << 22;

// One mesh per layer (hidden layers too when `include_hidden`), empty layers left out.
// `progress(done, total)` is called after each layer when set.
std::vector<Mesh> scene_meshes(const SceneData& scene, bool include_hidden = false,
                               const std::function<void(size_t, size_t)>& progress = {});

// How many hidden layers hold painted voxels: what scene_meshes leaves out without
// `include_hidden` (so a refusal to export nothing can say why). Reads the nodes only.
size_t painted_hidden_layers(const SceneData& scene);

// The writer for a path's extension (case-insensitive): Assimp's exporter id .glb -> "glb2",
// .gltf -> "gltf2", .obj -> "obj", .ply -> "ply" (ASCII: Assimp 5.2 misreads its own binary PLY
// colours), or .stl -> "stl", binary STL, which PolyVox writes itself. Throws MeshExportError for
// any other extension, naming the ones it knows (kMeshFormats).
std::string mesh_format_for(const std::string& path);
inline constexpr const char* kMeshFormats = ".glb, .gltf, .obj, .ply or .stl";

// Writes the meshes to `path` in the format its extension names. glTF: a node per mesh, named
// after it, with its placement as the node's transform and the mesh in that frame; COLOR_0 in
// linear light (srgb_to_linear of the painted colour); a white material (its base colour
// multiplies COLOR_0). OBJ, PLY, STL: world positions; OBJ and PLY keep the painted sRGB values
// (PLY as the nearest byte); STL has no colour. Companion files are written beside `path`: an
// .obj's .mtl, a .gltf's .bin. Each file is written atomically (core/files.h), the largest first,
// so a full disk fails before anything changed; a kill leaves old files or new ones, links are
// followed, modes kept. Throws MeshExportError naming the file: when `meshes` is empty (nothing
// to export: nothing is written), or with Assimp's or the system's message when writing fails.
void write_meshes(const std::string& path, const std::vector<Mesh>& meshes);

}  // namespace pv::interchange
