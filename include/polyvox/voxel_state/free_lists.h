// free_lists.h — rebuilding the Heap Buffer from the trees alone, on a host snapshot: every node
// not reachable from a head becomes free, threaded in index order into the heap sets as
// heap_init does (balanced lengths, middle links halfway). Used where whole trees are written
// back at known indices (undo, redo, opening a scene), after which the old lists mean nothing.
#pragma once

#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

// Makes `nodes[0..count)` heap set `set`'s whole list, in that order, each node cleared to FREE
// and the middle link at the halfway point ((length - 1) / 2 from the head).
void thread_free_list(VoxelStateSnapshot& snapshot, uint32_t set, const uint32_t* nodes, size_t count);

// Returns the number of free nodes. Throws std::invalid_argument when a tree is malformed (a child
// out of range, a node reached twice).
uint64_t rebuild_free_lists(VoxelStateSnapshot& snapshot);

}  // namespace pv
