// content_bounds.h — the box the material of one SVO fills, found by descending a few levels
// from the root (one gather of the next level's nodes per level), never reading the whole tree.
// What "frame the painting" aims at: coarse by design, the box is exact to the cells of the
// deepest level read, which is at most kContentBoundsLevels below the root and stops early once a
// level would need more than kContentBoundsNodes nodes.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

inline constexpr int kContentBoundsLevels = 6;
inline constexpr size_t kContentBoundsNodes = 8192;

struct ContentBox {
    glm::vec3 min{0.0f};  // leaf-voxel units of the SVO, 0..2^depth
    glm::vec3 max{0.0f};
};

// Nothing painted: nullopt.
std::optional<ContentBox> content_bounds(const VoxelState& state, SvoId svo);

}  // namespace pv
