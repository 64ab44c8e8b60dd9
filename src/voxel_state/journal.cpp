#include "polyvox/voxel_state/journal.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pv {

void undo_on_host(VoxelStateSnapshot& after, const JournalRecord& record) {
    if (record.heap_before.size() != after.heap.size())
        throw std::invalid_argument("undo: the record holds " + std::to_string(record.heap_before.size()) +
                                    " heap sets, the state " + std::to_string(after.heap.size()));
    for (const pv_journal_entry& e : record.entries)
        if (e.node != PV_NONE && e.node >= after.nodes.size())
            throw std::invalid_argument("undo: the record names node " + std::to_string(e.node) +
                                        ", past the state's " + std::to_string(after.nodes.size()) +
                                        " nodes");
    for (auto e = record.entries.rbegin(); e != record.entries.rend(); ++e)
        if (e->node != PV_NONE) after.nodes[e->node] = e->before;
    after.heap = record.heap_before;
}

Journal::Journal(VoxelState& state, uint32_t capacity_entries) : state_(state) {
    cl::Runtime& rt = state.runtime();
    cl_program program = rt.program_from_file("journal.cl");
    rollback_ = rt.kernel(program, "journal_rollback");
    mark_pages_ = rt.kernel(program, "journal_mark_pages");
    heap_before_ = rt.buffer(sizeof(pv_heap_set) * state.heap_sets(), "saved Heap Buffer");
    reserve(capacity_entries);
}

void Journal::reserve(uint32_t entries) {
    if (entries <= capacity_ && entries_) return;
    capacity_ = std::max(entries, 1024u);
    entries_ = state_.runtime().buffer(sizeof(pv_journal_entry) * size_t{capacity_}, "segment journal");
}

void Journal::begin() {
    state_.runtime().copy(state_.heap_buffer(), 0, heap_before_.get(), 0,
                          sizeof(pv_heap_set) * state_.heap_sets());
}

void Journal::rollback(uint32_t count) {
    cl::Runtime& rt = state_.runtime();
    count = std::min(count, capacity_);
    cl::set_args(rollback_.get(), state_.data_buffer(), entries_, count);
    rt.run(rollback_.get(), 1, "journal_rollback");
    rt.copy(heap_before_.get(), 0, state_.heap_buffer(), 0, sizeof(pv_heap_set) * state_.heap_sets());
    rt.finish();
}

void Journal::mark_changed(uint32_t count) {
    count = std::min(count, capacity_);
    if (count == 0) return;
    cl::set_args(mark_pages_.get(), entries_, count, state_.dirty_pages());
    state_.runtime().run(mark_pages_.get(), count, "journal_mark_pages");
    state_.pages_marked();
}

JournalRecord Journal::download(uint32_t count) const {
    JournalRecord record;
    count = std::min(count, capacity_);
    record.entries.resize(count);
    record.heap_before.resize(state_.heap_sets());
    state_.runtime().read(entries_.get(), 0, sizeof(pv_journal_entry) * count, record.entries.data());
    std::erase_if(record.entries, [](const pv_journal_entry& e) { return e.node == PV_NONE; });  // holes
    state_.runtime().read(heap_before_.get(), 0, sizeof(pv_heap_set) * record.heap_before.size(),
                          record.heap_before.data());
    return record;
}

}  // namespace pv
