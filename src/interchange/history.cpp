#include "polyvox/interchange/history.h"

#include <algorithm>
#include <cstring>

namespace pv::interchange {

size_t entry_bytes(const HistoryEntry& entry) {
    if (const auto* s = std::get_if<StrokeRecord>(&entry))
        return sizeof(StrokeRecord) + sizeof(NodeImage) * (s->before.size() + s->after.size()) +
               sizeof(pv_heap_set) * (s->heap_before.size() + s->heap_after.size());
    if (const auto* l = std::get_if<LayerRecord>(&entry))
        return sizeof(LayerRecord) + sizeof(NodeImage) * l->tree.size();
    return sizeof(LayerChangeRecord);
}

void History::begin_stroke(uint64_t layout_epoch) {
    open_.emplace();
    open_->layout_epoch = layout_epoch;
    redo_.clear();  // painting anew forgets what was undone
}

void History::add_segment(const JournalRecord& journal) {
    if (!open_) begin_stroke();
    if (open_->order.empty() && open_->heap_before.empty()) open_->heap_before = journal.heap_before;
    std::vector<uint64_t>& seen = open_->seen;
    for (const pv_journal_entry& e : journal.entries) {
        if (e.node == PV_NONE) continue;  // a hole (Journal drops them; never a bitmap of 2^32 bits)
        const size_t word = e.node / 64;
        const uint64_t bit = uint64_t{1} << (e.node % 64);
        if (word >= seen.size()) seen.resize(std::max(word + 1, 2 * seen.size()), 0);
        if (seen[word] & bit) continue;
        seen[word] |= bit;
        open_->order.push_back(e.node);
        open_->before.push_back({e.node, e.before});
    }
}

std::vector<uint32_t> History::touched() const { return open_ ? open_->order : std::vector<uint32_t>{}; }

bool History::end_stroke(const std::vector<pv_node>& after_images, std::vector<pv_heap_set> heap_after,
                         uint64_t layout_epoch) {
    if (!open_) return false;
    StrokeRecord record;
    bool changed = false;
    const bool complete = after_images.size() == open_->order.size();
    record.before = std::move(open_->before);
    record.after.resize(record.before.size());
    for (size_t i = 0; i < record.before.size(); ++i) {
        const pv_node after = i < after_images.size() ? after_images[i] : pv_node{};
        // Descent writes nodes that aggregation folds back: only a byte difference is a change.
        if (i < after_images.size() && std::memcmp(&record.before[i].node, &after, sizeof(pv_node)) != 0)
            changed = true;
        record.after[i] = {record.before[i].index, after};
    }
    record.heap_before = std::move(open_->heap_before);
    record.heap_after = std::move(heap_after);
    // Exact only when nothing but this stroke's segments changed the layout, and every image and
    // both heaps are known.
    const bool exact = complete && layout_epoch != kNoLayoutEpoch && layout_epoch == open_->layout_epoch &&
                       !record.heap_before.empty() && record.heap_before.size() == record.heap_after.size();
    record.layout_epoch = exact ? layout_epoch : kNoLayoutEpoch;
    open_.reset();
    if (changed) push(std::move(record));
    return changed;
}

void History::push(HistoryEntry entry) {
    redo_.clear();
    bytes_ += entry_bytes(entry);
    undo_.push_back(std::move(entry));
    trim();
}

bool History::merge_layer_change(const Layer& after) {
    if (undo_.empty()) return false;
    auto* change = std::get_if<LayerChangeRecord>(&undo_.back());
    if (!change || change->after.id != after.id) return false;
    change->after = after;
    return true;
}

void History::push_undone(HistoryEntry entry) {
    bytes_ += entry_bytes(entry);
    undo_.push_back(std::move(entry));
    trim();
}

std::optional<HistoryEntry> History::take_undo() {
    if (undo_.empty()) return std::nullopt;
    HistoryEntry e = std::move(undo_.back());
    undo_.pop_back();
    bytes_ -= entry_bytes(e);
    return e;
}

std::optional<HistoryEntry> History::take_redo() {
    if (redo_.empty()) return std::nullopt;
    HistoryEntry e = std::move(redo_.back());
    redo_.pop_back();
    return e;
}

void History::clear() {
    undo_.clear();
    redo_.clear();
    open_.reset();
    bytes_ = 0;
}

void History::trim() {
    while (bytes_ > max_bytes_ && undo_.size() > 1) {
        bytes_ -= entry_bytes(undo_.front());
        undo_.pop_front();
        ++dropped_;
    }
}

}  // namespace pv::interchange
