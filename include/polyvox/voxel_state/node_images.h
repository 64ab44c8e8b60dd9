// node_images.h — putting known node images and a Heap Buffer back in place on the device: the
// fast path of undo and redo (docs/history.md).
//
// A stroke's record holds the before- and after-image of every node it wrote (tree nodes and
// free-list links alike) and the Heap Buffer at both ends. When the state is exactly the
// stroke's other end, writing one side's images and heap gives back the state at that end byte
// for byte: one upload and one launch, whatever the size of the Voxel State, and only the
// written nodes' pages go to the renderer.
#pragma once

#include <vector>

#include "polyvox/gpu/journal.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

class NodeImageWriter {
public:
    explicit NodeImageWriter(VoxelState& state);

    // Writes each image at its node (every node at most once, all below the capacity) and the
    // whole Heap Buffer, and marks the written nodes changed. Throws std::invalid_argument for a
    // node past the capacity or a heap of the wrong size (nothing written).
    void write(const std::vector<pv_journal_entry>& images, const std::vector<pv_heap_set>& heap);

private:
    VoxelState& state_;
    cl::Kernel write_images_;
};

// The Heap Buffer as it is now (one small read).
std::vector<pv_heap_set> read_heap(const VoxelState& state);

}  // namespace pv
