// shader_program.h — GLSL programs built from files under shaders/, with C headers shared.
//
// A shader file may `#include "name.glsl"` (another file of shaders/, inlined once) and
// `#include "polyvox/..."` (a C header of include/: only its object-like `#define PV_...` lines
// are inlined, so node layout and trace constants are declared once for C++, OpenCL C and GLSL).
#pragma once

#include <glad/gl.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/core/build_error.h"
#include "polyvox/core/data_root.h"
#include "polyvox/gl/gl_handle.h"

namespace pv::gl {

// A shader that does not compile or a program that does not link: what() names the file(s) and
// holds the driver's info log, with a legend mapping GLSL source-string numbers to files.
struct ShaderSource {
    std::string text;                // expanded, ready for glShaderSource
    std::vector<std::string> files;  // files[k] is GLSL source-string number k (#line N k)
};

// shaders/<relative> under pv::data_root(), expanded. `defines` go right after #version.
ShaderSource load_shader(const std::string& relative, const std::string& defines = {});
// The same for any file (tests); GLSL includes resolve next to it, then in shaders/.
ShaderSource load_shader_file(const std::filesystem::path& file, const std::string& defines = {});

// The `#define PV_...` lines of a C header, as GLSL text (what an include of it expands to).
std::string c_header_defines(const std::string& header_text);

struct ShaderStage {
    GLenum type;  // GL_VERTEX_SHADER, ...
    ShaderSource source;
};

// Compiles and links; throws BuildError naming the failing file with its info log.
GlProgram build_program(const std::vector<ShaderStage>& stages);

// Location of a uniform, -1 when the linker removed it (glUniform* then ignores it).
GLint uniform_location(GLuint program, const char* name);

}  // namespace pv::gl
