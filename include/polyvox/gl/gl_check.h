// gl_check.h — OpenGL calls that fail loudly: the call's text, the error's name and file:line.
#pragma once

#include <stdexcept>
#include <string>

namespace pv::gl {

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "GL_INVALID_OPERATION" etc. for a glGetError() code.
std::string gl_error_name(unsigned code);

// Throws GlError naming `call` when glGetError reports anything (draining every queued error).
void check_gl(const char* call, const char* file, int line);

// Throws GlError unless an OpenGL 4.5 core context is current on this thread, saying what was
// found instead (no context, or its version and renderer).
void require_gl45_core();
// The decision itself, for tests: version as major * 10 + minor, core = the core profile bit.
std::string gl45_core_problem(const char* version_string, int version, bool core);

}  // namespace pv::gl

// Runs a GL call, then checks glGetError and throws naming the call.
#define PV_CHECK_GL(call)                              \
    do {                                               \
        call;                                          \
        ::pv::gl::check_gl(#call, __FILE__, __LINE__); \
    } while (0)
