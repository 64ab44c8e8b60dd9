// paint_segment.h — the Interchange's retry loop on the engine's flags (design 4.5.2) for one
// brush-stroke segment: apply it; on *need memory* grow the Data Buffer and apply again; when it
// cannot grow, cull detail from the SVO being painted and apply again at the coarser depth;
// when nothing is left to cull, refuse the segment and warn. Each way out is a value.
#pragma once

#include <string>
#include <vector>

#include "polyvox/yggdrasil/memory_manager.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::interchange {

enum class SegmentOutcome {
    kApplied,    // the segment is in the Voxel State (perhaps after growth or culling)
    kUnchanged,  // nothing to change (the tip missed the grid)
    kRefused,    // no memory could be found: nothing changed, `warnings` says why
};
const char* to_string(SegmentOutcome outcome);

struct PaintResult {
    SegmentOutcome outcome = SegmentOutcome::kUnchanged;
    StrokeStats stats;                  // of the last attempt
    uint32_t attempts = 0;              // applications of the segment
    std::vector<GrowResult> growths;    // successful growths, in order
    std::vector<CullResult> culls;      // successful culls, in order
    std::vector<std::string> warnings;  // for the artist: culled detail, refusals
    pv_stroke applied_stroke{};         // the segment as applied (rescaled after a cull)
};

// A segment in an SVO's leaf-voxel coordinates, re-expressed for that SVO at a depth lower by
// `levels` (each level halves positions, extents and speed).
pv_stroke rescale_for_depth(const pv_stroke& stroke, uint32_t levels);

PaintResult paint_segment(ToolExecuter& executer, MemoryManager& memory, SvoId svo, const std::string& tool,
                          const pv_stroke& stroke, const MemoryPolicy& policy = {});

}  // namespace pv::interchange
