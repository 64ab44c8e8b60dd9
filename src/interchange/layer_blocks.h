// layer_blocks.h — a scene layer's filled voxels as blocks, for the voxel exports (.vox, .vdb).
//
// A layer is read at a `level` (0 = the root, `depth` = leaf voxels), with the rules of
// surface_voxels.h: a SOLID node above that level is a block of 2^(level - l) voxels a side, each
// with the node's colour; a node at the level is one voxel, filled when it is SOLID or a MIXED node
// with children (its colour is then the summary). Everything here walks the nodes only, never the
// volume: a SOLID root at depth 20 is one block, however many voxels it stands for.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/gpu/node_layout.h"

namespace pv::interchange {

// \brief A cube of filled voxels of one colour, in the units of the level it was read at.
struct VoxelBlock {
    glm::u64vec3 origin{0};
    uint64_t side = 1;
    uint32_t rgba = 0;  // RGBA8, R in the lowest byte: sRGB bytes as painted
};

// Calls visit(block) for every block of the layer's compacted nodes (scene_file.h) read at
// `level`. Throws std::runtime_error for a child index out of range (a checked scene has none).
void for_each_block(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level,
                    const std::function<void(const VoxelBlock&)>& visit);

// The filled voxels at `level` (saturating at UINT64_MAX).
uint64_t count_voxels(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level);

// The coarsest level that holds all the detail: one below the deepest MIXED node with children
// (at least 1, at most `depth`), as detail_level (surface_voxels.h) says.
uint32_t finest_detail_level(const std::vector<pv_node>& nodes, uint32_t depth);

// The box of the filled voxels at `level`, [lo, hi) in that level's voxels; nullopt when empty.
struct BlockBox {
    glm::u64vec3 lo, hi;
};
std::optional<BlockBox> block_bounds(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level);

// Why a voxel export of `path` wrote nothing: "PATH: nothing to export: no visible layer has
// filled voxels (hidden layers do: --hidden exports them)".
std::string nothing_to_export(const std::string& path, bool include_hidden, bool hidden_with_voxels);

}  // namespace pv::interchange
