// build_error.h — a program that did not build: an OpenCL kernel or a GLSL shader. One class for
// both, so that whoever reports a build failure (a tool file with a typo, a broken shader) prints
// the file and the compiler's whole log the same way.
#pragma once

#include <stdexcept>
#include <string>

namespace pv {

class BuildError : public std::runtime_error {
public:
    BuildError(std::string file, std::string log, const std::string& message)
        : std::runtime_error(message), file_(std::move(file)), log_(std::move(log)) {}
    // The source file (or the name given to a source text) that failed.
    const std::string& file() const { return file_; }
    // The compiler's or linker's full log.
    const std::string& log() const { return log_; }

private:
    std::string file_;
    std::string log_;
};

}  // namespace pv
