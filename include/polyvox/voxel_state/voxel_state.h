// voxel_state.h — the Data, Head and Heap Buffers every part of Yggdrasil shares (design 4.1).
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "polyvox/cl/cl_runtime.h"
#include "polyvox/gpu/node_layout.h"
#include "polyvox/voxel_state/node_range.h"

namespace pv {

// A slot in the Head Buffer. Typed so that a slot is never mistaken for a node index.
struct SvoId {
    uint32_t slot = PV_NONE;
    bool valid() const { return slot != PV_NONE; }
    friend bool operator==(SvoId, SvoId) = default;
};

// Zero means "the documented default" for every field.
struct VoxelStateDesc {
    uint32_t capacity_nodes = 0;  // default kDefaultCapacityNodes
    uint32_t heap_sets = 0;       // default default_heap_sets(device)
    uint32_t max_svos = 0;        // default kDefaultMaxSvos
};

inline constexpr uint32_t kDefaultCapacityNodes = 1u << 22;  // 192 MiB of nodes
inline constexpr uint32_t kDefaultMaxSvos = 64;
// Heap sets per compute unit: enough independent lists to keep a GPU's resident threads busy
// (about 256 per NVIDIA SM / AMD CU in PolyVox's kernels), and a few per core on a CPU, where
// more sets only shorten the lists without adding parallelism.
inline constexpr uint32_t kHeapSetsPerGpuUnit = 256;
inline constexpr uint32_t kHeapSetsPerCpuUnit = 64;

uint32_t default_heap_sets(const cl::DeviceInfo& device);

// All three buffers as plain host data: for the validator, tests, journals and files.
struct VoxelStateSnapshot {
    std::vector<pv_node> nodes;
    std::vector<uint32_t> heads;  // PV_NONE for an unused slot
    std::vector<pv_heap_set> heap;
};

class OutOfNodes : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class VoxelState {
public:
    VoxelState(cl::Runtime& runtime, const VoxelStateDesc& desc = {});

    uint32_t capacity() const { return capacity_; }
    uint32_t heap_sets() const { return heap_sets_; }
    uint32_t max_svos() const { return max_svos_; }

    cl_mem data_buffer() const { return data_.get(); }
    cl_mem head_buffer() const { return heads_.get(); }
    cl_mem heap_buffer() const { return heap_.get(); }
    cl::Runtime& runtime() const { return runtime_; }

    // Allocates the root of a new, empty SVO of the given maximum depth (PV_MIN_DEPTH..PV_MAX_DEPTH,
    // default PV_DEFAULT_DEPTH). Throws OutOfNodes when no node or slot is free.
    SvoId create_svo(uint32_t depth = PV_DEFAULT_DEPTH);
    // Frees the SVO's whole subtree and its slot.
    void delete_svo(SvoId svo);
    uint32_t root(SvoId svo) const;
    uint32_t depth(SvoId svo) const;
    std::vector<SvoId> svos() const;

    // Total free nodes, read from the Heap Buffer.
    uint64_t free_nodes() const;

    // Grows the Data Buffer to `new_capacity` nodes: a new buffer, the old nodes copied, the new
    // ones threaded into the heap sets (in front of each list, the middle links re-centred). The
    // old cl_mem is released: holders of data_buffer() must ask again (data_generation() says
    // when). Throws std::invalid_argument for a capacity that is not larger or that the device
    // cannot hold in one buffer, cl::ClError when the device refuses the allocation; in both
    // cases nothing changed.
    void grow(uint32_t new_capacity);
    uint32_t data_generation() const { return data_generation_; }
    // Changes whenever the buffers change other than through journalled segments and exact
    // node-image writes (node_images.h): a restore, a growth, an SVO made or deleted. Undo's fast
    // path holds only within one epoch (docs/history.md).
    uint64_t layout_epoch() const { return layout_epoch_; }

    // The Memory Manager's culling lowers an SVO's depth (its leaves become twice as large).
    void set_depth(SvoId svo, uint32_t depth);

    // Node ranges of the Data Buffer written since the last call, sorted and coalesced; after a
    // growth or a restore, one range over the whole buffer; none for the free nodes a new state
    // starts with (no tree reaches them). The renderer's copy of the Data Buffer uploads exactly
    // these. Writers of the Data Buffer call mark_changed.
    std::vector<NodeRange> take_changed_ranges();
    void mark_changed(NodeRange range);
    void mark_all_changed() { mark_changed({0, capacity_}); }
    // One byte per page of 2^PV_DIRTY_PAGE_SHIFT nodes, for kernels that mark what they wrote;
    // call pages_marked() after queueing such a kernel.
    cl_mem dirty_pages() const { return dirty_pages_.get(); }
    void pages_marked() { device_pages_marked_ = true; }

    // The nodes at these indices as they are now (one gather on the device, one read).
    std::vector<pv_node> read_nodes(const std::vector<uint32_t>& indices) const;

    VoxelStateSnapshot snapshot() const;
    // Overwrites all three buffers; the snapshot must have this state's sizes.
    void restore(const VoxelStateSnapshot& snapshot);
    // Overwrites all three buffers with packed trees and nothing else: tree i (its nodes numbered
    // from its root, 0) is written after the trees before it, from node 0, its child indices
    // shifted by where it starts, and its root goes into slot i; every node after the last tree is
    // threaded into balanced free lists on the device, as a new Voxel State's are. The trees are
    // taken as sound (interchange's check_compacted); they must fit the capacity and the slots.
    // The same bytes as restore() of the snapshot interchange::scene_snapshot builds, without
    // building it on the host; the changed ranges are the trees' nodes only.
    void restore_packed(std::span<const std::span<const pv_node>> trees);

private:
    void check_slot(SvoId svo, const char* what) const;

    cl::Runtime& runtime_;
    uint32_t capacity_;
    uint32_t heap_sets_;
    uint32_t max_svos_;
    cl::Buffer data_;
    cl::Buffer heads_;
    cl::Buffer heap_;
    cl::Buffer status_;
    cl::Buffer dirty_pages_;
    cl::Kernel init_nodes_;
    cl::Kernel init_sets_;
    cl::Kernel append_runs_;
    cl::Kernel svo_create_;
    cl::Kernel svo_delete_;
    cl::Kernel gather_;
    std::vector<uint32_t> head_mirror_;  // host copy of the Head Buffer, kept in step by this class
    std::vector<uint32_t> depths_;       // per slot; the SVO's maximum depth
    std::vector<NodeRange> changed_;     // since the last take_changed_ranges
    bool device_pages_marked_ = false;
    uint32_t data_generation_ = 0;
    uint64_t layout_epoch_ = 0;
};

}  // namespace pv
