// tool_executer.h — applies one brush-stroke segment to one SVO with an injected tool (design 4.2.4).
//
// A tool is kernels/tools/<name>.cl defining tool_descend, tool_leaf and tool_aggregate (see
// docs/tools.md). The executer injects it into kernels/tool_executer.cl, builds it once, and
// runs the template: descend level by level from the root (work items striding over each level's
// list, children allocated from the work item's own heap set), evaluate leaves, commit them,
// then aggregate back up so every level summarises its children. A segment is queued whole and
// its counters are read once, at its end.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/gpu/stroke.h"
#include "polyvox/voxel_state/journal.h"
#include "polyvox/voxel_state/voxel_state.h"
#include "polyvox/yggdrasil/tool_errors.h"
#include "polyvox/yggdrasil/tool_header.h"

namespace pv {

// A device error during a segment whose rollback failed too: the Voxel State may hold part of
// the segment. what() has both errors. The caller must validate the state and stop painting.
class VoxelStateDamaged : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every kernels/tools/*.cl, sorted by name, with what its header declares (tool_header.h). A
// tool whose header does not parse is listed all the same, with the default weight mode and no
// parameters, so that the menus show it; ToolExecuter::load reports its header's error.
std::vector<ToolInfo> list_tools();

// One tool's header, read from its file now. Throws StrokeError for a name that is no tool file
// (the message lists the tools) and ToolBuildError for a header that does not parse.
ToolInfo tool_info(const std::string& name);

// How a segment ended. Only kApplied changed the Voxel State.
enum class SegmentStatus {
    kApplied,     // committed
    kUnchanged,   // the swept tip missed the grid, or nothing in it needed changing
    kNeedMemory,  // a heap set ran dry: rolled back byte for byte; grow (or cull) and retry
};
const char* to_string(SegmentStatus status);

// What one segment did, for the Interchange, benchmarks and the log.
struct StrokeStats {
    SegmentStatus status = SegmentStatus::kUnchanged;
    bool changed = false;                  // status == kApplied
    uint32_t levels = 0;                   // levels descended
    uint64_t frontier_nodes = 0;           // nodes descended into or applied, over all levels
    uint64_t applied = 0;                  // nodes whose new state the tool's leaf function set
    uint32_t journal_entries = 0;          // nodes saved by the segment's journal
    uint32_t attempts = 0;                 // runs of the segment (see apply)
    uint32_t estimated_nodes_per_set = 0;  // the conservative need checked before the segment
    bool balanced_first = false;           // the heap sets were balanced before the last run
};

// A conservative bound on the nodes one work item (heap set) may allocate for this prepared
// stroke in an SVO of `depth`, with `sets` heap sets: eight children for each frontier entry the
// work item may handle at each level, counting every cube that overlaps the swept tip's bounds.
uint32_t estimate_nodes_per_set(const pv_stroke& prepared, uint32_t depth, uint32_t sets);

struct ExecuterOptions {
    // Journal every write so a failed segment rolls back. Off only to measure what the journal
    // costs (bench_memory_manager): a failure then leaves a half-applied segment.
    bool journal = true;
    // The journal's first size in entries; it doubles (rerunning the segment) when too small.
    uint32_t journal_entries = kDefaultJournalEntries;
    // The work lists' first size in entries (level pool and apply list each); 0: from the
    // stroke's bounds. They grow, rerunning the segment, when too small, and keep their size.
    uint32_t list_entries = 0;
};

class ToolExecuter {
public:
    explicit ToolExecuter(VoxelState& state, ExecuterOptions options = {});
    ~ToolExecuter();

    // Loads (injects and builds) a tool; already-loaded tools are kept. Throws ToolBuildError
    // (the compiler's message, or the header's: tool_header.h), and the tools loaded before keep
    // working.
    const ToolInfo& load(const std::string& name);
    // Hot reload: builds the tool again from its file as it is now and uses it from the next
    // segment on. When the new text does not build, the last good build stays in use and the
    // compiler's first error comes back ("tool ... does not compile: kernels/tools/<name>.cl line
    // L, column C: ..."); nothing when it built.
    std::optional<std::string> reload(const std::string& name);

    // Applies one segment as a transaction. `stroke` has its given fields filled (p0, p1,
    // extent, orientation, colour, params, weight, speed, phase, shape); root and depth come from
    // the SVO. The params go to the tool as given, zeros included: the caller fills the tool's
    // defaults (apply_param_defaults, tool_header.h) where it wants them. Before it runs, the
    // shortest heap set is checked against estimate_nodes_per_set and the sets balanced when
    // short. A heap set running dry rolls it back; unless the sets were balanced, they are and it
    // runs again, else it returns kNeedMemory. A full journal or work list rolls it back, grows
    // and runs it again. An OpenCL error rolls it back and is rethrown. Throws StrokeError for
    // bad input (nothing changed).
    StrokeStats apply(SvoId svo, const std::string& tool, pv_stroke stroke);

    // The journal of the last applied segment, for undo.
    JournalRecord last_journal() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A stroke with sensible defaults: a dab of an ellipsoid tip of `diameter` voxels at p, white,
// weight 1, identity orientation.
pv_stroke make_stroke(float x0, float y0, float z0, float x1, float y1, float z1, float diameter);

// Validates and derives the stroke (pv_stroke_prepare) with the tool's weight mode; a refusal
// throws StrokeError naming what was wrong. Shared by the executer and the CPU reference.
void prepare_stroke(pv_stroke& stroke, WeightMode mode);

}  // namespace pv
