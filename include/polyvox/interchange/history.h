// history.h — undo and redo for the Interchange's Engine (docs/history.md).
//
// A stroke (begin to end) is recorded from its segments' journals: the first before-image of
// every node the stroke wrote that was part of a tree when the stroke began, and at the end the
// after-image of every written node that is part of a tree then. Undo writes the before-images
// back and rebuilds the free lists from the trees (free_lists.h); redo writes the after-images.
// Nodes the stroke allocated need no record: they fall out of the trees and become free again.
// Layer creation and deletion keep the layer's whole tree; moves and settings keep the layer's
// fields. Entries are undone last-first; a new entry drops the redo side. The total size is
// bounded (default 256 MiB), the oldest entries dropped first.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <variant>
#include <vector>

#include "polyvox/interchange/layer.h"
#include "polyvox/voxel_state/journal.h"

namespace pv::interchange {

struct NodeImage {
    uint32_t index = 0;
    pv_node node{};
};

struct StrokeRecord {
    std::vector<NodeImage> before;  // tree nodes before the stroke, as they were
    std::vector<NodeImage> after;   // tree nodes after the stroke, as they are
};

// A layer made (undo removes it) or deleted (undo brings it back), with its tree.
struct LayerRecord {
    bool created = true;
    Layer layer;
    uint32_t depth = 0;
    uint32_t root = PV_NONE;
    std::vector<NodeImage> tree;
};

// A layer's transform, visibility or mirror changed.
struct LayerChangeRecord {
    Layer before, after;
};

using HistoryEntry = std::variant<StrokeRecord, LayerRecord, LayerChangeRecord>;

size_t entry_bytes(const HistoryEntry& entry);
inline constexpr size_t kDefaultHistoryBytes = size_t{256} << 20;

class History {
public:
    explicit History(size_t max_bytes = kDefaultHistoryBytes) : max_bytes_(max_bytes) {}

    // Recording a stroke: begin, then each applied segment's journal, then end with the
    // after-images of `touched()` read back.
    void begin_stroke();
    bool stroke_open() const { return open_.has_value(); }
    void add_segment(const JournalRecord& journal);
    // The indices the open stroke wrote, for reading their after-images.
    std::vector<uint32_t> touched() const;
    // Returns whether the stroke changed any node (a stroke that changed nothing leaves no entry).
    bool end_stroke(const std::vector<pv_node>& after_images);

    void push(HistoryEntry entry);
    // When the newest entry is a change of `after`'s layer, makes `after` its new end state (one
    // grab is one entry however many frames it lasts). False when there is no such entry.
    bool merge_layer_change(const Layer& after);
    std::optional<HistoryEntry> take_undo();
    std::optional<HistoryEntry> take_redo();
    void push_redo(HistoryEntry entry) { redo_.push_back(std::move(entry)); }
    void push_undone(HistoryEntry entry);  // back onto the undo side after a redo
    void clear();

    size_t undo_count() const { return undo_.size(); }
    size_t redo_count() const { return redo_.size(); }
    size_t bytes() const { return bytes_; }
    size_t max_bytes() const { return max_bytes_; }
    uint64_t dropped() const { return dropped_; }

private:
    struct OpenStroke {
        std::unordered_map<uint32_t, pv_node> first;  // earliest before-image of each written node
        std::vector<uint32_t> order;
    };
    void trim();

    size_t max_bytes_;
    size_t bytes_ = 0;
    uint64_t dropped_ = 0;
    std::deque<HistoryEntry> undo_;
    std::vector<HistoryEntry> redo_;
    std::optional<OpenStroke> open_;
};

}  // namespace pv::interchange
