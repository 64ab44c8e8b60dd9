#include "polyvox/gl/gl_check.h"

#include <glad/gl.h>

#include <cstdio>

namespace pv::gl {

std::string gl_error_name(unsigned code) {
    switch (code) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        default: {
            char buf[32];
            std::snprintf(buf, sizeof buf, "GL error 0x%04x", code);
            return buf;
        }
    }
}

void check_gl(const char* call, const char* file, int line) {
    GLenum code = glGetError();
    if (code == GL_NO_ERROR) return;
    std::string names = gl_error_name(code);
    // Errors queue up; drain them so the next check reports only its own call.
    for (int i = 0; i < 16 && (code = glGetError()) != GL_NO_ERROR; ++i) names += ", " + gl_error_name(code);
    throw GlError(std::string(call) + " failed: " + names + " at " + file + ":" + std::to_string(line));
}

std::string gl45_core_problem(const char* version_string, int version, bool core) {
    if (version_string == nullptr)
        return "no OpenGL context is current on this thread (create a HeadlessGl or a WindowGl first)";
    if (version < 45 || !core)
        return std::string("OpenGL 4.5 core is required, got \"") + version_string + "\"" +
               (core ? "" : " (not a core profile)");
    return {};
}

void require_gl45_core() {
    // glad's pointers are null until some context loaded them: that too means "no context".
    const char* version =
        glGetString != nullptr ? reinterpret_cast<const char*>(glGetString(GL_VERSION)) : nullptr;
    GLint major = 0, minor = 0, profile = 0;
    if (version != nullptr) {
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    }
    const std::string problem =
        gl45_core_problem(version, major * 10 + minor, (profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
    if (!problem.empty()) throw GlError(problem);
}

}  // namespace pv::gl
