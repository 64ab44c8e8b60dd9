// memory_report.h — what the Memory Manager tells the Interchange about free memory (design
// 4.2.6), with the thresholds of docs/memory.md.
#pragma once

#include <cstdint>
#include <string>

namespace pv {

enum class MemoryLevel {
    kOk,        // nothing to do
    kLow,       // grow soon (between strokes), warn if growth is capped
    kCritical,  // the next large stroke will run a heap set dry: grow now, or cull
};

// Thresholds on the free fraction of the Data Buffer. A stroke needs room for its descent
// before aggregation gives nodes back (a thick stroke transiently takes several times what it
// keeps), so "low" comes early: growth doubles the buffer, and doing it between strokes keeps
// it out of a stroke's way.
inline constexpr double kLowFreeFraction = 0.35;
inline constexpr double kCriticalFreeFraction = 0.10;
// Balancing is due when the shortest free list is below this share of the mean.
inline constexpr double kImbalancedSetShare = 0.25;

struct MemoryReport {
    uint64_t capacity_nodes = 0;
    uint64_t used_nodes = 0;
    uint64_t free_nodes = 0;
    uint32_t heap_sets = 0;
    uint32_t min_set_length = 0;
    uint32_t max_set_length = 0;
    double mean_set_length = 0.0;
    uint64_t capacity_bytes = 0;  // the Data Buffer
    uint64_t used_bytes = 0;
    uint64_t free_bytes = 0;
    MemoryLevel level = MemoryLevel::kOk;
    bool needs_balancing = false;  // min_set_length < kImbalancedSetShare * mean_set_length

    // One line for the log and the UI: "used 1.2 MiB of 192 MiB (0.6 %), sets 31..33 free, ok".
    std::string summary() const;
};

// The level for these counts (the rule docs/memory.md states).
MemoryLevel classify(uint64_t capacity_nodes, uint64_t free_nodes);
const char* to_string(MemoryLevel level);

}  // namespace pv
