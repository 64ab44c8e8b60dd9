// tool_errors.h — the two ways a tool or a stroke is refused before anything in the Voxel State
// changes. Apart from tool_executer.h so that the tool-header parser (tool_header.h), which the
// executer itself uses, can throw them too.
#pragma once

#include <stdexcept>

namespace pv {

// A stroke the executer refuses (NaN, zero extent, bad quaternion, unknown tool, a parameter out of
// its tool's range, ...). Nothing in the Voxel State changed.
class StrokeError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// A tool file that does not build or whose header does not parse: names the file, the line and
// what is wrong (the compiler's message, or the header's).
class ToolBuildError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace pv
