#include "polyvox/interchange/paint_segment.h"

#include <algorithm>
#include <cmath>

namespace pv::interchange {

const char* to_string(SegmentOutcome outcome) {
    switch (outcome) {
        case SegmentOutcome::kApplied:
            return "applied";
        case SegmentOutcome::kUnchanged:
            return "unchanged";
        case SegmentOutcome::kRefused:
            return "refused";
    }
    return "?";
}

pv_stroke rescale_for_depth(const pv_stroke& stroke, uint32_t levels) {
    pv_stroke s = stroke;
    const float f = std::ldexp(1.0f, -static_cast<int>(levels));
    for (int k = 0; k < 3; ++k) {
        s.p0[k] *= f;
        s.p1[k] *= f;
        s.extent[k] *= f;
    }
    s.speed *= f;
    return s;
}

PaintResult paint_segment(ToolExecuter& executer, MemoryManager& memory, SvoId svo, const std::string& tool,
                          const pv_stroke& stroke, const MemoryPolicy& policy) {
    PaintResult result;
    result.applied_stroke = stroke;
    // Each round either applies, or grows, or culls one level: growth is bounded by the device
    // and culling by PV_MAX_DEPTH, so this ends.
    for (;;) {
        ++result.attempts;
        result.stats = executer.apply(svo, tool, result.applied_stroke);
        if (result.stats.status == SegmentStatus::kApplied) {
            result.outcome = SegmentOutcome::kApplied;
            return result;
        }
        if (result.stats.status == SegmentStatus::kUnchanged) {
            result.outcome = SegmentOutcome::kUnchanged;
            return result;
        }
        // Enough for every heap set to hold the segment's estimated need, at least.
        const uint64_t need = uint64_t{result.stats.estimated_nodes_per_set} * memory.state().heap_sets();
        const GrowResult grown =
            memory.grow(policy, static_cast<uint32_t>(std::min<uint64_t>(need, UINT32_MAX)));
        if (grown.grown) {
            result.growths.push_back(grown);
            continue;
        }
        const CullResult culled = memory.cull(svo, policy);
        if (culled.culled) {
            result.culls.push_back(culled);
            result.warnings.push_back("memory is full (" + grown.reason + "): SVO " +
                                      std::to_string(svo.slot) + " lost its finest level of detail (depth " +
                                      std::to_string(culled.depth_before) + " -> " +
                                      std::to_string(culled.depth_after) + ", " +
                                      std::to_string(culled.nodes_freed) + " nodes freed)");
            result.applied_stroke = rescale_for_depth(result.applied_stroke, 1);
            continue;
        }
        result.outcome = SegmentOutcome::kRefused;
        result.warnings.push_back("the stroke was not applied: memory is full (" + grown.reason +
                                  ") and nothing is left to cull (" + culled.reason + ")");
        return result;
    }
}

}  // namespace pv::interchange
