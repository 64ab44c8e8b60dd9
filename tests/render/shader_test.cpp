// The shader loader and the shaders' C twins: included C headers give GLSL the same constants,
// surface.glsl decodes every byte pair as pv_surface_decode does, a broken shader names its file
// and log, and a missing GL 4.5 context is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "polyvox/gl/gl_check.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/shader_program.h"
#include "polyvox/gpu/surface.h"
#include "polyvox/render/trace_constants.h"

namespace pv::render::test {
namespace {

const std::string kTestShaders = std::string(POLYVOX_SOURCE_DIR) + "/tests/render/shaders/";

TEST(ShaderSource, CHeaderIncludesKeepOnlyObjectLikeDefines) {
    const std::string glsl = gl::c_header_defines(
        "#ifndef GUARD\n#define GUARD\n#define PV_A 3u /* why */\n#define PV_F(x) (x)\n  #  define PV_B "
        "1.0f\n"
        "typedef int pv_t;\n");
    EXPECT_EQ(glsl, "#define PV_A 3u /* why */\n#define PV_B 1.0f\n");
}

TEST(ShaderSource, ExpandsIncludesOnceWithLineDirectives) {
    const gl::ShaderSource s = gl::load_shader("svo_trace.frag", "#define PV_DATA_CHUNKS 1\n");
    EXPECT_EQ(s.text.rfind("#version 450 core\n#define PV_DATA_CHUNKS 1\n", 0), 0u);
    EXPECT_NE(s.text.find("#define PV_NODE_SIZE 48"), std::string::npos);
    EXPECT_NE(s.text.find("#define PV_LOD_SCALE"), std::string::npos);
    EXPECT_EQ(s.text.find("#include"), std::string::npos);
    EXPECT_EQ(s.text.find("typedef"), std::string::npos);
    ASSERT_GE(s.files.size(), 5u);  // the file, nodes, surface, light, trace
    EXPECT_NE(s.files[1].find("nodes.glsl"), std::string::npos);
    EXPECT_NE(s.text.find("#line 1 1\n"), std::string::npos);
}

class ShaderGlTest : public ::testing::Test {
protected:
    void SetUp() override { gl_ = std::make_unique<gl::HeadlessGl>(); }
    std::unique_ptr<gl::HeadlessGl> gl_;
};

TEST_F(ShaderGlTest, SurfaceDecodeAndConstantsMatchTheCHeaders) {
    gl::GlProgram program =
        gl::build_program({{GL_COMPUTE_SHADER, gl::load_shader_file(kTestShaders + "surface_probe.comp")}});
    GLuint buffers[2];
    glCreateBuffers(2, buffers);
    glNamedBufferStorage(buffers[0], 65536 * 16, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(buffers[1], 64, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
    glUseProgram(program.get());
    glDispatchCompute(65536 / 64, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> decoded(65536 * 4);
    uint32_t constants[16] = {};
    glGetNamedBufferSubData(buffers[0], 0, GLsizeiptr(decoded.size() * 4), decoded.data());
    glGetNamedBufferSubData(buffers[1], 0, sizeof constants, constants);
    glDeleteBuffers(2, buffers);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    EXPECT_EQ(constants[0], uint32_t(PV_NODE_SIZE));
    EXPECT_EQ(constants[1], PV_NONE);
    EXPECT_EQ(constants[2], PV_META_MIXED);
    EXPECT_EQ(constants[3], PV_COVERAGE_FULL);
    EXPECT_EQ(constants[4], uint32_t(PV_TRACE_STACK_SIZE));
    float cutoff;
    std::memcpy(&cutoff, &constants[5], 4);
    EXPECT_EQ(cutoff, PV_TRACE_MIN_TRANSMITTANCE);
    EXPECT_EQ(constants[6], uint32_t(PV_NODE_OFFSET_CHILD));

    for (uint32_t i = 0; i < 65536; ++i) {
        const pv_u8 s[3] = {pv_u8(i & 255u), pv_u8(i >> 8), pv_u8((i * 7u) & 255u)};
        float n[3], offset;
        const int present = pv_surface_decode(s, n, &offset);
        const float* g = &decoded[size_t(i) * 4];
        if (!present) {
            ASSERT_EQ(g[0], 0.0f) << i;
            continue;
        }
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(g[k], n[k], 1e-5f) << "byte pair " << i << " component " << k;
        ASSERT_NEAR(g[3], offset, 1e-6f) << "byte pair " << i;
    }
}

TEST_F(ShaderGlTest, CompileFailureNamesTheFileAndGivesTheLog) {
    try {
        gl::build_program({{GL_FRAGMENT_SHADER, gl::load_shader_file(kTestShaders + "broken.frag")}});
        FAIL() << "broken.frag compiled";
    } catch (const BuildError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("broken.frag"), std::string::npos) << what;
        EXPECT_NE(what.find("undeclared_variable"), std::string::npos) << what;
        EXPECT_NE(e.file().find("broken.frag"), std::string::npos);
        EXPECT_FALSE(e.log().empty());
    }
}

TEST_F(ShaderGlTest, MissingShaderFileIsNamed) {
    try {
        gl::load_shader("no_such_shader.frag");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_shader.frag"), std::string::npos) << e.what();
    }
}

TEST(GlContext, MissingContextIsAClearError) {
    { gl::HeadlessGl gl; }  // loads GL, then releases the context: nothing is current now
    try {
        gl::require_gl45_core();
        FAIL() << "no error without a current context";
    } catch (const gl::GlError& e) {
        EXPECT_NE(std::string(e.what()).find("no OpenGL context is current"), std::string::npos) << e.what();
    }
}

TEST(GlContext, OldOrCompatibilityContextIsAClearError) {
    EXPECT_NE(gl::gl45_core_problem("3.3 (Core Profile) Mesa 22.3.6", 33, true)
                  .find("OpenGL 4.5 core is required, got \"3.3"),
              std::string::npos);
    EXPECT_NE(gl::gl45_core_problem("4.5 (Compatibility Profile)", 45, false).find("not a core profile"),
              std::string::npos);
    EXPECT_EQ(gl::gl45_core_problem("4.5 (Core Profile)", 45, true), "");
    EXPECT_EQ(gl::gl45_core_problem("4.6 (Core Profile)", 46, true), "");
}

TEST(GlCheck, NamesTheCallAndTheError) {
    gl::HeadlessGl gl;
    try {
        PV_CHECK_GL(glBindBuffer(GL_SHADER_STORAGE_BUFFER, 123456u));
        FAIL();
    } catch (const gl::GlError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("glBindBuffer(GL_SHADER_STORAGE_BUFFER, 123456u)"), std::string::npos) << what;
        EXPECT_NE(what.find("GL_INVALID_OPERATION"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace pv::render::test
