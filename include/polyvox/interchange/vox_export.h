// vox_export.h — a scene's voxels as a MagicaVoxel .vox file (version 150, docs/export.md, Voxel
// exports), written from the published chunk specification (ephtracy/voxel-model,
// MagicaVoxel-file-format-vox.txt and -vox-extension.txt): models (SIZE, XYZI), the scene graph
// (nTRN, nGRP, nSHP), one LAYR per layer and a 255-colour palette (RGBA).
//
// Each exported layer is one group of models: a model is at most 256 voxels a side, so a larger
// layer is cut into 256^3 tiles. PolyVox's y is up and MagicaVoxel's z is: a voxel (i, j, k) of a
// layer becomes (x, y, z) = (i, -1 - k, j), a rotation about x, so a painting keeps its handedness.
// Colours are the painted sRGB bytes; past 255 distinct colours they are quantised (median cut).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {

// MagicaVoxel's model limit: a byte per coordinate.
inline constexpr uint32_t kVoxModelSide = 256;
// Per layer, at most this many voxels (64 MiB of XYZI) and this many a side (8 models): a layer
// finer than that is written at the finest coarser level that fits, and its report says so.
inline constexpr uint64_t kMaxVoxLayerVoxels = uint64_t{1} << 24;
inline constexpr uint64_t kMaxVoxSide = 2048;
// Per file: the voxels of all layers together (128 MiB of XYZI, about twice that while writing).
inline constexpr uint64_t kMaxVoxFileVoxels = uint64_t{1} << 25;
// Palette indices 1..255 hold colours; 0 is empty.
inline constexpr uint32_t kVoxPaletteColours = 255;

class VoxExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// \brief What was written for one layer.
struct VoxLayerReport {
    std::string name;
    uint32_t depth = 0;         // the layer's depth
    uint32_t level = 0;         // the level written: one voxel of the file is 2^(depth - level) leaves
    bool coarsened = false;     // level is coarser than the layer's detail (lossy)
    bool hidden = false;        // written with _hidden (only with include_hidden)
    bool rotated = false;       // the layer's orientation is not the identity: .vox has none, dropped
    double voxel_metres = 0.0;  // the size of one written voxel
    uint64_t voxels = 0;        // voxels written
    uint32_t models = 0;        // tiles: SIZE/XYZI pairs
};

// \brief The file and what went into it.
struct VoxExport {
    std::vector<uint8_t> bytes;
    std::vector<VoxLayerReport> layers;  // the layers written, in table order
    uint32_t distinct_colours = 0;       // in the voxels written (sRGB, alpha ignored)
    uint32_t palette_colours = 0;        // palette entries used, at most kVoxPaletteColours
    uint32_t largest_colour_error = 0;   // 0 unless quantised: the largest channel difference (0..255)
    bool mixed_voxel_sizes = false;      // layers' written voxels differ in size: .vox has one size
};

// True when `path` ends in .vox (any case).
bool is_vox_path(const std::string& path);

// The .vox file of the scene's layers (hidden ones too when `include_hidden`). Throws
// VoxExportError naming `name`: when nothing is filled, when the voxels of all layers together pass
// kMaxVoxFileVoxels (naming the layer), or a layer's position beyond what 32-bit .vox positions hold.
VoxExport encode_vox(const SceneData& scene, bool include_hidden, const std::string& name);

// encode_vox written to `path` atomically (core/files.h). The returned bytes are left empty.
VoxExport write_vox(const std::string& path, const SceneData& scene, bool include_hidden);

}  // namespace pv::interchange
