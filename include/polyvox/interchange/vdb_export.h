// vdb_export.h — a scene's voxels as an OpenVDB .vdb file (docs/export.md, Voxel exports), through
// Debian's libopenvdb, an optional component: a build without it refuses .vdb with a message.
//
// Two grids per layer, both with the layer's transform (voxel size, rotation, translation; world
// units are metres; a voxel's index is its place in the layer's grid, its centre at index + ½
// voxel of the layer's frame): "<layer>.density", a FloatGrid (fog volume) that is 1 in every
// filled voxel, and "<layer>.Cd", a Vec3SGrid with the voxel's colour in linear RGB (the painted
// sRGB decoded), as volume renderers read colour. A SOLID block is written as OpenVDB tiles, so
// memory and the file follow the tree's nodes, not the volume.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {

// OpenVDB's memory for one layer's two grids, estimated from the nodes before any is made: a layer
// that needs more at full detail is written at the finest coarser level that fits (lossy, and the
// report says so). The whole file may need at most kMaxVdbFileBytes.
inline constexpr uint64_t kMaxVdbLayerBytes = uint64_t{512} << 20;
inline constexpr uint64_t kMaxVdbFileBytes = uint64_t{1} << 30;

class VdbExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// \brief What was written for one layer.
struct VdbLayerReport {
    std::string name;
    std::string density_grid, colour_grid;  // the grids' names
    uint32_t depth = 0;                     // the layer's depth
    uint32_t level = 0;                     // the level written: a grid voxel is 2^(depth - level) leaves
    bool coarsened = false;                 // coarser than the layer's detail (lossy)
    double voxel_metres = 0.0;              // the grids' voxel size
    uint64_t voxels = 0;                    // active voxels in each grid
    uint64_t estimated_bytes = 0;           // OpenVDB memory for both grids, as estimated
};

struct VdbExport {
    std::vector<VdbLayerReport> layers;  // the layers written, in table order
    uint64_t file_bytes = 0;
};

// True when `path` ends in .vdb (any case).
bool is_vdb_path(const std::string& path);

// Whether this build has OpenVDB (CMake found it: POLYVOX_HAVE_OPENVDB).
bool vdb_export_available();

// Throws the VdbExportError write_vdb would (naming `path`) when this build has no OpenVDB, so a
// command can refuse before it reads the scene.
void require_vdb_export(const std::string& path);

// The estimate behind kMaxVdbLayerBytes for a layer read at `level` (layer_blocks.h's rules).
uint64_t estimate_vdb_bytes(const SceneLayer& layer, uint32_t level);

// Writes the scene's layers (hidden ones too when `include_hidden`) to `path` atomically
// (core/files.h). Throws VdbExportError naming `path`: in a build without OpenVDB, when nothing is
// filled, when the layers together pass kMaxVdbFileBytes (naming the layer), or when OpenVDB fails.
VdbExport write_vdb(const std::string& path, const SceneData& scene, bool include_hidden);

}  // namespace pv::interchange
