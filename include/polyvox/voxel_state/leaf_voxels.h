// leaf_voxels.h — the filled leaf voxels of one SVO, read from a host snapshot, for comparing the
// Tool Executer's results with the CPU reference (reference_tools.h) and for tests.
//
// A node at level l (the root is level 0) covers a cube of 2^(depth - l) leaf voxels a side:
//   - a PV_META_SOLID node without children stands for every leaf voxel of its cube, each with the
//     node's colour (attr[PV_ATTR_COLOUR]) and surface bytes;
//   - a PV_META_MIXED node recurses into its children (child c covers the octant x = c & 1,
//     y = (c >> 1) & 1, z = (c >> 2) & 1; a missing child is empty);
//   - a PV_META_EMPTY node, or a MIXED node without children, is empty.
// Anything else is a broken tree and throws std::runtime_error naming the node: a child index out
// of range, a FREE node in the tree, a SOLID or EMPTY node with children, a leaf-level node with
// children, a meta value that is none of the above.
#pragma once

#include <cstdint>
#include <vector>

#include "polyvox/gpu/node_layout.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

struct LeafVoxel {
    uint32_t i = 0, j = 0, k = 0;
    uint32_t rgba = 0;
    pv_u8 surface[3] = {0, 0, 0};
    friend bool operator==(const LeafVoxel&, const LeafVoxel&) = default;
};

// Every filled leaf voxel of the SVO whose root is `root` and whose depth is `depth`, sorted by
// (i, j, k). Throws std::out_of_range for a root out of range or a depth outside
// PV_MIN_DEPTH..PV_MAX_DEPTH, std::runtime_error for a broken tree (see above).
std::vector<LeafVoxel> leaf_voxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth);

// Nodes reachable from `root`, the root included. Throws std::out_of_range for an index out of
// range and std::runtime_error when a node is reached twice (a cycle or a shared node).
uint64_t count_tree_nodes(const VoxelStateSnapshot& s, uint32_t root);

}  // namespace pv
