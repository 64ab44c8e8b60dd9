// tool_header.h — what a tool file declares about itself in its comment header (docs/tools.md):
// how it reads the trigger's weight, and up to four named parameters with their ranges.
//
// The header is the file's first lines that are blank or `//` comments. A line there whose
// comment starts with `@` is a declaration:
//
//   // @weight strength                          (or scales-tip, the default)
//   // @param falloff 0 1 0.5 how soft the edge is  (name, min, max, default, description)
//
// Parameters map in declaration order to pv_stroke::params[0..3]. The executer passes a stroke's
// params as the caller gave them; a caller that wants the tool's defaults asks for them here
// (apply_param_defaults), and one that sets a parameter by name has it range-checked (set_param).
#pragma once

#include <string>
#include <vector>

#include "polyvox/gpu/stroke.h"
#include "polyvox/yggdrasil/tool_errors.h"

namespace pv {

// How a tool reads the stroke's weight, from the tool file's `// @weight` line.
enum class WeightMode { kScalesTip, kStrength };

// One `// @param` line: params[i] of the stroke, i its place among the tool's @param lines.
struct ToolParam {
    std::string name;  // a-z, 0-9 and _, starting with a letter or _
    float min = 0.0f;
    float max = 0.0f;
    float default_value = 0.0f;  // within min..max
    std::string description;     // the rest of the line; may be empty
};

// A tool has at most as many parameters as pv_stroke has slots.
constexpr size_t kMaxToolParams = 4;

struct ToolInfo {
    std::string name;  // file name without .cl
    std::string path;  // relative to the data root: kernels/tools/<name>.cl
    WeightMode weight_mode = WeightMode::kScalesTip;
    std::vector<ToolParam> params;  // in declaration order, at most kMaxToolParams
};

// What the header of `source` declares. `path` names the file in errors. Throws ToolBuildError
// "<path> line <n>: ..." for a bad number, min > max, a default outside min..max, a repeated
// name or @weight, a fifth @param, a bad @weight value or an unknown @keyword.
struct ToolHeader {
    WeightMode weight_mode = WeightMode::kScalesTip;
    std::vector<ToolParam> params;
};
ToolHeader parse_tool_header(const std::string& source, const std::string& path);

// The stroke's params become the tool's defaults; slots the tool declares no parameter for
// become 0.
void apply_param_defaults(const ToolInfo& tool, pv_stroke& stroke);

// The tool's parameter `name` (its index in params[]), or -1 when it has none of that name.
int param_index(const ToolInfo& tool, const std::string& name);

// Sets the tool's parameter `name` in the stroke. Throws StrokeError naming the tool and the
// parameter when the tool has no such parameter or the value is outside its range (or not finite).
void set_param(const ToolInfo& tool, pv_stroke& stroke, const std::string& name, float value);

}  // namespace pv
