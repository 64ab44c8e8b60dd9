// memory_manager.h — the Memory Manager (design 4.2.6): balances the Heap Buffer's free lists,
// reports free memory, grows the Data Buffer and, when it cannot grow, culls detail.
//
// The Interchange's retry loop (interchange/paint_segment.h) calls grow() and cull() when the
// Tool Executer raises *need memory*; every outcome is a value, never a crash.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "polyvox/gpu/heap_summary.h"
#include "polyvox/voxel_state/voxel_state.h"
#include "polyvox/yggdrasil/memory_report.h"

namespace pv {

// The shortest and longest free list and the total, from the device reduction.
struct HeapBalance {
    uint32_t min_length = 0;
    uint32_t max_length = 0;
    uint64_t total = 0;
    uint32_t spread() const { return max_length - min_length; }
};

// The design's bound on how far one exchange walks a middle link (kernels/heap.clh PV_HEAP_WALK).
inline constexpr uint32_t kDesignWalkLinks = 16;

struct MemoryPolicy {
    // Largest Data Buffer the artist allows, in nodes; 0: as large as the device allows.
    uint64_t max_capacity_nodes = 0;
    // Growth multiplies the capacity by this (at least enough for the request).
    double growth_factor = 2.0;
    // Balancing passes after a growth or a cull.
    uint32_t balance_passes = 4;
};

struct GrowResult {
    bool grown = false;
    uint32_t capacity_before = 0;
    uint32_t capacity_after = 0;
    std::string reason;  // why not, when not grown
};

struct CullResult {
    bool culled = false;
    uint32_t depth_before = 0;
    uint32_t depth_after = 0;
    uint64_t nodes_freed = 0;
    std::string reason;  // why not, when not culled
};

class MemoryManager {
public:
    explicit MemoryManager(VoxelState& state);
    const VoxelState& state() const { return state_; }

    // `passes` full passes (even depths, then odd) of tail swaps, then the reduction.
    HeapBalance balance(uint32_t passes, uint32_t walk_links = kDesignWalkLinks);
    // The passes only, queued, journalling every link they rewrite into an operation's journal
    // (journal.h: its status and count in `counters`): for balancing inside a transaction.
    void balance_journalled(uint32_t passes, cl_mem journal, uint32_t journal_capacity, cl_mem counters);
    // Only the reduction.
    HeapBalance measure();
    // Queues the shortest list's length into counters[index], which must hold 0xFFFFFFFF: the
    // Tool Executer ends a segment with it and reads it with its other counters, so the next
    // segment knows whether to balance first without reading the Heap Buffer.
    void queue_shortest_set(cl_mem counters, uint32_t index);
    MemoryReport report();

    // The largest capacity growth may reach under `policy` (device buffer limit, 3/4 of the
    // device's memory, the policy's cap, and below PV_NONE).
    uint32_t growth_limit(const MemoryPolicy& policy) const;
    // Grows to max(capacity * factor, capacity + at_least) capped at growth_limit, then balances.
    GrowResult grow(const MemoryPolicy& policy, uint32_t at_least = 0);
    // Frees the deepest level of `svo`: nodes one level above become leaves holding the summary
    // they had (SOLID when at least half their cube was material), the levels above are
    // re-summarised, and the SVO's depth drops by one, so its voxels are twice as large: the
    // painting loses resolution, not shape. Refused at PV_MIN_DEPTH.
    CullResult cull(SvoId svo, const MemoryPolicy& policy);

private:
    void run_passes(uint32_t passes, uint32_t walk_links, cl_mem journal, uint32_t journal_capacity,
                    cl_mem counters);

    VoxelState& state_;
    cl::Kernel balance_;
    cl::Kernel reduce_;
    cl::Kernel shortest_;
    cl::Kernel expand_;
    cl::Kernel cull_;
    cl::Kernel cull_aggregate_;
    cl::Buffer partial_;
    cl::Buffer counter_;
};

}  // namespace pv
