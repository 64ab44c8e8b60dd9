#include <string>
#include <vector>

#include "gl_fixture.h"

namespace pv::render::test {
namespace {

constexpr const char* kShader = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Out { uint values[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    values[i] = i * 3u + 7u;
}
)";

GLuint compile_compute(const char* source) {
    const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    std::string log(1024, '\0');
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    EXPECT_TRUE(ok) << log;
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glDeleteShader(shader);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    EXPECT_TRUE(ok);
    return program;
}

TEST_F(GlTest, ComputeShaderWritesSsbo) {
    constexpr GLuint kCount = 256;
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, kCount * sizeof(GLuint), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);

    const GLuint program = compile_compute(kShader);
    glUseProgram(program);
    glDispatchCompute(kCount / 64, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);

    std::vector<GLuint> values(kCount);
    glGetNamedBufferSubData(buffer, 0, kCount * sizeof(GLuint), values.data());
    for (GLuint i = 0; i < kCount; ++i) ASSERT_EQ(values[i], i * 3 + 7) << "at " << i;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    glDeleteProgram(program);
    glDeleteBuffers(1, &buffer);
}

}  // namespace
}  // namespace pv::render::test
