// node_range.h — a run of consecutive nodes in the Data Buffer, as the writers of the Voxel
// State report them to its readers (the renderer's copy of the Data Buffer).
#pragma once

#include <cstdint>
#include <vector>

namespace pv {

struct NodeRange {
    uint32_t first = 0;
    uint32_t count = 0;
    uint32_t end() const { return first + count; }
    friend bool operator==(const NodeRange&, const NodeRange&) = default;
};

// Sorts the ranges and merges those that overlap or touch.
std::vector<NodeRange> coalesce(std::vector<NodeRange> ranges);

}  // namespace pv
