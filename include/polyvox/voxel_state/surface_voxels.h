// surface_voxels.h — what a surface needs from one SVO, found by walking its tree and never its
// interior: a SOLID node high in the tree stands for 8^k voxels, and a 269-byte scene whose root
// is SOLID at depth 20 holds 2^60 of them. Everything here costs time and memory in proportion to
// the tree's nodes and the exposed surface, not to the volume.
//
// The SVO is read at a `level` (0 = the root, `depth` = leaf voxels; leaf_voxels.h has the node
// rules): each node at that level is one voxel, filled when anything below it is, with the node's
// colour and surface bytes (for a MIXED node, its summary). Voxel coordinates are in units of that
// level's voxels: 0 .. 2^level - 1 on each axis. Outside the SVO's cube is empty.
//
// The snapshot must hold a sound tree (one validated by the scene reader or kept by the engine);
// a child index out of range throws std::runtime_error.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv {

class SurfaceVoxels {
public:
    SurfaceVoxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth, uint32_t level);

    uint32_t level() const { return level_; }
    // The voxel at (i, j, k): nullopt when it is empty or outside the cube.
    std::optional<LeafVoxel> at(int64_t i, int64_t j, int64_t k) const;
    // Faces between a filled voxel and an empty one (or the outside): the surface's area in
    // voxel faces. Counted by whole patches, so a SOLID block's face costs one step, not s^2.
    // Stops counting (and returns more than `stop_above`) once the count passes `stop_above`.
    uint64_t exposed_faces(uint64_t stop_above = UINT64_MAX) const;
    // Every filled voxel with at least one exposed face, sorted by (i, j, k). Call it only when
    // exposed_faces() is affordable: there are at most that many.
    std::vector<LeafVoxel> exposed_voxels() const;

private:
    struct Block {
        glm::i64vec3 origin;
        int64_t size;
        uint32_t node;
    };
    // Calls emit(block, axis, side, patch origin, patch size) for each exposed patch; after each
    // block, stops when done() says so.
    template <class Emit, class Done>
    void for_each_exposed_patch(Emit&& emit, Done&& done) const;
    template <class Emit>
    void patches(const Block& b, int axis, int side, glm::i64vec3 origin, int64_t size, Emit& emit) const;
    // The node whose cube holds the cube [origin, origin + size) — exactly that cube, or a larger
    // SOLID or EMPTY one; PV_NONE when that space is empty (a missing child). `outside` when the
    // cube lies outside the SVO.
    uint32_t covering(glm::i64vec3 origin, int64_t size, int64_t* covered_size) const;

    const VoxelStateSnapshot& s_;
    uint32_t root_;
    uint32_t level_;
    std::vector<Block> blocks_;  // the SOLID nodes above `level` and every filled node at it
};

// The coarsest level that holds all of the SVO's detail: one below its deepest MIXED node (at
// least 1, at most `depth`). Reading the SVO there loses nothing: below it every node is SOLID.
uint32_t detail_level(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth);

// How many leaf voxels the SVO fills (saturating at UINT64_MAX), from its nodes alone.
uint64_t count_filled_voxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth);

// The box of the filled leaf voxels, [lo, hi) in leaf voxel units; nullopt when nothing is filled.
struct VoxelBox {
    glm::dvec3 lo, hi;
};
std::optional<VoxelBox> filled_bounds(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth);

}  // namespace pv
