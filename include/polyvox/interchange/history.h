// history.h — undo and redo for the Interchange's Engine (docs/history.md).
//
// A stroke (begin to end) is recorded from its segments' journals: the first before-image of
// every node the stroke wrote (tree nodes and free-list links alike) and the Heap Buffer when it
// began, and at the end the after-image of the same nodes and the Heap Buffer then. When the
// state is exactly the stroke's other end — same layout epoch, same heap, same images of the
// written nodes, which undo checks first — undo writes the before-images and heap back on the
// device (node_images.h) and redo the after-images: byte for byte, in milliseconds. Otherwise
// (a growth or a rebuild since) undo writes the before-images of the tree nodes on a snapshot and
// rebuilds the free lists from the trees (free_lists.h); nodes the stroke allocated fall out of
// the trees and become free again.
// Layer creation and deletion keep the layer's whole tree; moves and settings keep the layer's
// fields. Entries are undone last-first; a new entry drops the redo side. The total size is
// bounded (default 256 MiB), the oldest entries dropped first.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <variant>
#include <vector>

#include "polyvox/interchange/layer.h"
#include "polyvox/voxel_state/journal.h"

namespace pv::interchange {

struct NodeImage {
    uint32_t index = 0;
    pv_node node{};
};

// No layout epoch: the state's layout changed during the stroke (a growth), so only the
// rebuilding path can undo it.
inline constexpr uint64_t kNoLayoutEpoch = UINT64_MAX;

struct StrokeRecord {
    std::vector<NodeImage> before;  // every node the stroke wrote, as it was before the stroke
    std::vector<NodeImage> after;   // the same nodes (same order), as they are after it
    std::vector<pv_heap_set> heap_before, heap_after;
    uint64_t layout_epoch = kNoLayoutEpoch;  // VoxelState::layout_epoch() for the whole stroke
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

    // Recording a stroke: begin with the state's layout epoch, then the journal of every
    // segment that ran (applied or not: a segment that changed no voxel may still have moved
    // free-list links), then end with the after-images of `touched()` and the Heap Buffer read
    // back, and the layout epoch then.
    void begin_stroke(uint64_t layout_epoch = kNoLayoutEpoch);
    bool stroke_open() const { return open_.has_value(); }
    void add_segment(const JournalRecord& journal);
    // The indices the open stroke wrote, for reading their after-images.
    std::vector<uint32_t> touched() const;
    // Returns whether the stroke changed any node (a stroke that changed nothing leaves no entry).
    bool end_stroke(const std::vector<pv_node>& after_images, std::vector<pv_heap_set> heap_after = {},
                    uint64_t layout_epoch = kNoLayoutEpoch);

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
    // The entry the next undo takes, if any.
    const HistoryEntry* newest() const { return undo_.empty() ? nullptr : &undo_.back(); }
    size_t redo_count() const { return redo_.size(); }
    size_t bytes() const { return bytes_; }
    size_t max_bytes() const { return max_bytes_; }
    uint64_t dropped() const { return dropped_; }

private:
    // No default member initialisers: clang decides std::optional<OpenStroke>'s constructibility
    // while History is still incomplete, and a nested struct with them is not constructible there.
    // The stroke's nodes in the order first written, each with its earliest before-image. `seen`
    // is a bitmap over node indices (1 bit a node: 512 KiB for 2^22 nodes), so a large stroke's
    // hundreds of thousands of journal entries are deduplicated without hashing, and the record
    // is moved out at the end, not rebuilt.
    struct OpenStroke {
        std::vector<NodeImage> before;
        std::vector<uint32_t> order;
        std::vector<uint64_t> seen;
        std::vector<pv_heap_set> heap_before;  // from the first segment's journal
        uint64_t layout_epoch;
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
