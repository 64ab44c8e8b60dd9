#include "polyvox/yggdrasil/tool_program.h"

#include <algorithm>
#include <stdexcept>

#include "polyvox/yggdrasil/tool_executer.h"

namespace pv {
namespace {

constexpr const char* kToolMarker = "//@TOOL@";

std::string inject(const std::string& templ, const std::string& tool_source, const std::string& tool_path) {
    const size_t marker = templ.find(kToolMarker);
    if (marker == std::string::npos)
        throw std::runtime_error("kernels/tool_executer.cl has lost its " + std::string(kToolMarker) +
                                 " marker");
    const size_t marker_line =
        1 + static_cast<size_t>(std::count(templ.begin(), templ.begin() + marker, '\n'));
    const size_t rest = templ.find('\n', marker);
    return templ.substr(0, marker) + "#line 1 \"" + tool_path + "\"\n" + tool_source + "\n#line " +
           std::to_string(marker_line + 1) + " \"kernels/tool_executer.cl\"\n" +
           (rest == std::string::npos ? std::string() : templ.substr(rest + 1));
}

}  // namespace

ToolProgram tool_program(const std::string& tool) {
    const std::string path = "kernels/tools/" + tool + ".cl";
    return {path, inject(pv::read_data_file("kernels/tool_executer.cl"), pv::read_data_file(path), path)};
}

ToolPrebuilder::ToolPrebuilder(cl::Runtime& runtime)
    : thread_([this, &runtime] {
          try {
              for (const ToolInfo& tool : list_tools()) {
                  if (stop_.load()) break;
                  try {
                      const ToolProgram program = tool_program(tool.name);
                      runtime.program_from_source(program.name, program.source);
                      built_.fetch_add(1);
                  } catch (const std::exception&) {
                      // Reported by ToolExecuter::load when the tool is used.
                  }
              }
          } catch (const std::exception&) {
              // No tools folder: load() says so when a tool is asked for.
          }
          done_.store(true);
      }) {}

ToolPrebuilder::~ToolPrebuilder() {
    stop_.store(true);
    thread_.join();
}

}  // namespace pv
