// journal.h — the transaction log of one stroke segment (docs/memory.md).
//
// Kernels append each node's previous 48 bytes before they change it (kernels/journal.clh); the
// Journal saves the Heap Buffer before the segment. rollback() replays the entries backwards and
// puts the Heap Buffer back, so the Voxel State is byte for byte what it was. A finished
// segment's JournalRecord is what undo keeps.
#pragma once

#include <cstdint>
#include <vector>

#include "polyvox/gpu/journal.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

// A host copy of a journal: enough to take a snapshot of the state after the segment back to
// the state before it (undo_on_host).
struct JournalRecord {
    std::vector<pv_journal_entry> entries;  // in the order they were written
    std::vector<pv_heap_set> heap_before;   // the whole Heap Buffer before the segment
};

// Replays `record` backwards onto `after`; throws std::invalid_argument when it does not fit.
void undo_on_host(VoxelStateSnapshot& after, const JournalRecord& record);

inline constexpr uint32_t kDefaultJournalEntries = 1u << 16;  // 3.3 MB; grows on demand

class Journal {
public:
    explicit Journal(VoxelState& state, uint32_t capacity_entries = kDefaultJournalEntries);

    cl_mem entries() const { return entries_.get(); }
    uint32_t capacity() const { return capacity_; }

    // Saves the Heap Buffer (queued): call before the segment's first kernel.
    void begin();
    // Makes room for at least `entries` (contents are not kept: call between segments).
    void reserve(uint32_t entries);
    // Replays entries [0, count) from last to first and restores the saved Heap Buffer.
    void rollback(uint32_t count);
    // Marks the Voxel State's dirty pages from entries [0, count) of a segment that committed.
    void mark_changed(uint32_t count);
    JournalRecord download(uint32_t count) const;

private:
    VoxelState& state_;
    uint32_t capacity_ = 0;
    cl::Buffer entries_;
    cl::Buffer heap_before_;
    cl::Kernel rollback_;
    cl::Kernel mark_pages_;
};

}  // namespace pv
