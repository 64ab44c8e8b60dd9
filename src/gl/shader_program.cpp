#include "polyvox/gl/shader_program.h"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "polyvox/core/data_root.h"

namespace pv::gl {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read shader file " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Expander {
    fs::path shader_dir;   // data_root()/shaders
    fs::path include_dir;  // data_root()/include
    ShaderSource out;
    std::set<std::string> included;  // each GLSL file and C header is inlined once

    // Appends `path` as GLSL source string number `files.size()`.
    void expand(const fs::path& path, const std::string& defines, bool top) {
        const int number = static_cast<int>(out.files.size());
        out.files.push_back(path.string());
        std::istringstream lines(read_text(path));
        static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
        std::string line;
        int line_no = 0;
        bool saw_version = false;
        if (!top) out.text += "#line 1 " + std::to_string(number) + "\n";
        while (std::getline(lines, line)) {
            ++line_no;
            std::smatch m;
            if (top && !saw_version && line.rfind("#version", 0) == 0) {
                // Defines must follow #version, which must come first.
                saw_version = true;
                out.text += line + "\n" + defines + "#line " + std::to_string(line_no + 1) + " 0\n";
                continue;
            }
            if (!std::regex_match(line, m, include_re)) {
                out.text += line + "\n";
                continue;
            }
            const std::string name = m[1];
            const bool c_header = name.rfind("polyvox/", 0) == 0;
            fs::path target = c_header ? include_dir / name : path.parent_path() / name;
            if (!c_header && !fs::exists(target)) target = shader_dir / name;
            const std::string key = fs::weakly_canonical(target).string();
            if (included.insert(key).second) {
                if (c_header) {
                    out.text += "// from " + name + "\n" + c_header_defines(read_text(target));
                } else {
                    expand(target, {}, false);
                }
            }
            out.text += "#line " + std::to_string(line_no + 1) + " " + std::to_string(number) + "\n";
        }
    }
};

std::string legend(const std::vector<std::string>& files) {
    std::string text;
    for (size_t k = 0; k < files.size(); ++k)
        text += "  source " + std::to_string(k) + " = " + files[k] + "\n";
    return text;
}

GlShader compile(GLenum type, const ShaderSource& source) {
    GlShader shader(glCreateShader(type));
    if (!shader) throw std::runtime_error("glCreateShader failed for " + source.files.front());
    const char* text = source.text.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = 0, length = 0;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    glGetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader.get(), length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    throw BuildError(source.files.front(), log,
                     "shader " + source.files.front() + " failed to compile:\n" + log + "\n(where\n" +
                         legend(source.files) + ")");
}

}  // namespace

std::string c_header_defines(const std::string& header_text) {
    // Object-like PV_ macros only: function-like ones and the C-only shims are not GLSL.
    static const std::regex define_re(R"(^\s*#\s*define\s+(PV_[A-Z0-9_]+)([ \t]+.*)$)");
    std::istringstream lines(header_text);
    std::string line, out;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_match(line, m, define_re)) out += "#define " + m[1].str() + m[2].str() + "\n";
    }
    return out;
}

ShaderSource load_shader_file(const fs::path& file, const std::string& defines) {
    const fs::path root = pv::data_root();
    Expander e{root / "shaders", root / "include", {}, {}};
    e.expand(file, defines, true);
    return std::move(e.out);
}

ShaderSource load_shader(const std::string& relative, const std::string& defines) {
    return load_shader_file(fs::path(pv::data_root()) / "shaders" / relative, defines);
}

GlProgram build_program(const std::vector<ShaderStage>& stages) {
    GlProgram program(glCreateProgram());
    if (!program) throw std::runtime_error("glCreateProgram failed");
    std::vector<GlShader> shaders;
    std::string names;
    for (const ShaderStage& stage : stages) {
        shaders.push_back(compile(stage.type, stage.source));
        glAttachShader(program.get(), shaders.back().get());
        names += (names.empty() ? "" : " + ") + stage.source.files.front();
    }
    glLinkProgram(program.get());
    GLint ok = 0, length = 0;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.get(), length, nullptr, log.data());
        throw BuildError(names, log, "program " + names + " failed to link:\n" + log);
    }
    for (const GlShader& s : shaders) glDetachShader(program.get(), s.get());
    return program;
}

GLint uniform_location(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

}  // namespace pv::gl
