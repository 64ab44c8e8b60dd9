// validator.h — checks every invariant of the Voxel State on a host copy of its buffers.
//
// Every node is reachable from exactly one head or lies on exactly one free list; there are no
// cycles; every child index is in range or PV_NONE; each heap set's length, middle link and count
// of links after the middle are exact; used + free = capacity. Violations are sentences.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

struct ValidationReport {
    std::vector<std::string> violations;  // at most kMaxViolations, then one "... and N more" line
    uint64_t used_nodes = 0;              // reachable from a head
    uint64_t free_nodes = 0;              // on a free list
    bool ok() const { return violations.empty(); }
    std::string to_string() const;  // all violations, one a line
};

inline constexpr size_t kMaxViolations = 64;

ValidationReport validate(const VoxelStateSnapshot& state);

}  // namespace pv
