// test_heaps.h — Heap Buffers in shapes the Memory Manager must cope with, built on the host.
#pragma once

#include <cstdint>
#include <vector>

#include "polyvox/voxel_state/voxel_state.h"

namespace pv::test {

// Rewrites `state` (which must hold no SVO) so that free list s has exactly lengths[s] nodes
// (their sum must be the capacity), taken from the nodes in a shuffled order, each middle link
// at its halfway point. Throws std::invalid_argument when the lengths do not fit.
void set_free_lists(VoxelState& state, const std::vector<uint32_t>& lengths, uint32_t seed);

// `sets` lengths drawn uniformly from 0..max_length (at least one non-zero).
std::vector<uint32_t> random_lengths(uint32_t sets, uint32_t max_length, uint32_t seed);

uint64_t total_length(const std::vector<uint32_t>& lengths);

}  // namespace pv::test
