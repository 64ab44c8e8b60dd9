// tool_executer.h — applies one brush-stroke segment to one SVO with an injected tool (design 4.2.4).
//
// A tool is kernels/tools/<name>.cl defining tool_descend, tool_leaf and tool_aggregate (see
// docs/tools.md). The executer injects it into kernels/tool_executer.cl, builds it once, and
// runs the template: descend level by level from the root (one work item per frontier node,
// children allocated from the work item's own heap set), evaluate leaves, commit them, then
// aggregate back up so every level summarises its children.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/gpu/stroke.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv {

// A stroke the executer refuses (NaN, zero extent, bad quaternion, unknown tool, ...). Nothing
// in the Voxel State changed.
class StrokeError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// A tool file that does not build: names the file, the line and the compiler's message.
class ToolBuildError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// How a tool reads the stroke's weight, from the tool file's `// @weight` line.
enum class WeightMode { kScalesTip, kStrength };

struct ToolInfo {
    std::string name;  // file name without .cl
    std::string path;  // relative to the data root: kernels/tools/<name>.cl
    WeightMode weight_mode = WeightMode::kScalesTip;
};

// Every kernels/tools/*.cl, sorted by name.
std::vector<ToolInfo> list_tools();

// What one segment did, for benchmarks and the log.
struct StrokeStats {
    bool changed = false;              // false: the swept tip missed the grid (or weight 0)
    uint32_t levels = 0;               // levels descended
    uint64_t frontier_nodes = 0;       // nodes visited over all levels
    uint64_t applied = 0;              // nodes whose new state the tool's leaf function set
};

class ToolExecuter {
  public:
    explicit ToolExecuter(VoxelState& state);
    ~ToolExecuter();

    // Loads (injects and builds) a tool; already-loaded tools are kept. Throws ToolBuildError,
    // and the tools loaded before keep working.
    const ToolInfo& load(const std::string& name);

    // Applies one segment. `stroke` has its given fields filled (p0, p1, extent, orientation,
    // colour, params, weight, speed, phase, shape); root and depth come from the SVO. Throws
    // StrokeError for bad input, OutOfNodes when a heap set runs dry.
    StrokeStats apply(SvoId svo, const std::string& tool, pv_stroke stroke);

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
