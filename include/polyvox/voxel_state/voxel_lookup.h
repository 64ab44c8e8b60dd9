// voxel_lookup.h — one leaf voxel of an SVO, read straight from the device: the node path from
// the root down to the node that answers for that voxel, one 48-byte read per level, never a
// snapshot of the Data Buffer. For asking about a few voxels at a time (the colour dropper);
// leaf_voxels.h is for reading a whole SVO.
//
// The node rules are leaf_voxels.h's: a SOLID node without children answers for every leaf voxel
// of its cube (a collapsed block high in the tree answers at once); EMPTY, a missing child, or a
// MIXED node without children is empty. A tree that breaks those rules on the path (a FREE node,
// an unknown meta, a child index past the capacity, children under a SOLID, EMPTY or leaf-level
// node) throws std::runtime_error naming the node; a device error throws cl::ClError.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

struct VoxelSample {
    bool filled = false;
    // The answering node's colour attribute (RGBA8, R in the lowest byte); 0 when empty.
    uint32_t rgba = 0;
    // `rgba` as the renderer reads it (pv_rgba8_channel, unpackUnorm4x8): channel / 255, linear.
    glm::vec4 colour{0.0f};
    pv_u8 surface[3] = {0, 0, 0};
    // The node that answered (PV_NONE for a missing child) and its level: the SVO's depth for a
    // leaf voxel, less for a collapsed SOLID block or for empty space higher up.
    uint32_t node = PV_NONE;
    uint32_t level = 0;
};

// Leaf voxel `voxel` (0 .. 2^depth - 1 on each axis) of `svo`, at the SVO's current depth;
// nullopt for an index outside that range. Throws std::invalid_argument for a slot without an SVO.
std::optional<VoxelSample> sample_voxel(const VoxelState& state, SvoId svo, glm::ivec3 voxel);

// The same for several voxels, in order; each node on their paths is read once (neighbouring
// voxels share all but the last levels of their paths).
std::vector<std::optional<VoxelSample>> sample_voxels(const VoxelState& state, SvoId svo,
                                                      std::span<const glm::ivec3> voxels);

}  // namespace pv
