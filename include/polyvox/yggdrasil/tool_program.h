// tool_program.h — one tool's OpenCL program, and building every tool ahead of its first use.
//
// The Tool Executer's program for a tool is kernels/tool_executer.cl with kernels/tools/<name>.cl
// pasted at its marker (#line directives keep compiler messages in the tool's own file). The
// Runtime caches programs by name and text, so a program the ToolPrebuilder built on its thread
// is the one ToolExecuter::load finds: the first stroke of a tool never waits for the compiler
// (unless it comes before the prebuilder reached that tool: then it waits for that one build).
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "polyvox/cl/cl_runtime.h"

namespace pv {

struct ToolProgram {
    std::string name;    // "kernels/tools/<tool>.cl": the Runtime's cache key and the errors' file
    std::string source;  // the template with the tool injected
};

// Throws std::runtime_error when the tool file or the template cannot be read.
ToolProgram tool_program(const std::string& tool);

// Builds every kernels/tools/*.cl on a thread of its own; joins it when destroyed (after the
// build under way, if any). A tool that does not build is skipped here: ToolExecuter::load
// reports it, with the compiler's message, when the artist picks it.
class ToolPrebuilder {
public:
    explicit ToolPrebuilder(cl::Runtime& runtime);
    ~ToolPrebuilder();
    ToolPrebuilder(const ToolPrebuilder&) = delete;
    ToolPrebuilder& operator=(const ToolPrebuilder&) = delete;

    // Whether every tool has been tried (for tests and the log).
    bool done() const { return done_.load(); }
    // How many tools built (known once done()).
    int built() const { return built_.load(); }

private:
    std::atomic<bool> stop_{false};
    std::atomic<bool> done_{false};
    std::atomic<int> built_{0};
    std::thread thread_;
};

}  // namespace pv
