#include "polyvox/yggdrasil/memory_report.h"

#include <cstdio>

namespace pv {

MemoryLevel classify(uint64_t capacity_nodes, uint64_t free_nodes) {
    const double free_fraction = capacity_nodes ? double(free_nodes) / double(capacity_nodes) : 0.0;
    if (free_fraction < kCriticalFreeFraction) return MemoryLevel::kCritical;
    if (free_fraction < kLowFreeFraction) return MemoryLevel::kLow;
    return MemoryLevel::kOk;
}

const char* to_string(MemoryLevel level) {
    switch (level) {
        case MemoryLevel::kOk:
            return "ok";
        case MemoryLevel::kLow:
            return "low";
        case MemoryLevel::kCritical:
            return "critical";
    }
    return "?";
}

std::string MemoryReport::summary() const {
    char line[256];
    const double mib = 1024.0 * 1024.0;
    std::snprintf(
        line, sizeof line,
        "used %.1f MiB of %.1f MiB (%.1f %%), %u heap sets holding %u..%u free nodes (mean %.0f), %s",
        double(used_bytes) / mib, double(capacity_bytes) / mib,
        capacity_nodes ? 100.0 * double(used_nodes) / double(capacity_nodes) : 0.0, heap_sets, min_set_length,
        max_set_length, mean_set_length, to_string(level));
    if (needs_balancing) return std::string(line) + ", needs balancing";
    return line;
}

}  // namespace pv
