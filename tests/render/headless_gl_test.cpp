#include <array>
#include <cstdint>
#include <string>

#include "gl_fixture.h"

namespace pv::render::test {
namespace {

TEST_F(GlTest, ContextIsOpenGl45Core) {
    EXPECT_GE(gl_->gl_major() * 10 + gl_->gl_minor(), 45) << gl_->gl_version();
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(GLAD_GL_VERSION_4_5);
    EXPECT_FALSE(gl_->gl_renderer().empty());
    EXPECT_TRUE(gl_->egl_platform() == "surfaceless" || gl_->egl_platform() == "device");
    RecordProperty("gl_version", gl_->gl_version());
    RecordProperty("gl_renderer", gl_->gl_renderer());
}

TEST_F(GlTest, ShaderStorageBuffersAreAvailable) {
    GLint bindings = 0, block_size = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &bindings);
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block_size);
    EXPECT_GE(bindings, 8);
    EXPECT_GE(block_size, 1 << 24);  // GL 4.3 minimum: 16 MiB
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTest, ClearsFboAndReadsBack) {
    Fbo fbo(16, 8);
    ASSERT_EQ(fbo.status(), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const std::array<uint8_t, 4> p = fbo.read_pixel(3, 5);
    EXPECT_EQ(p[0], 255);
    EXPECT_NEAR(p[1], 128, 1);
    EXPECT_EQ(p[2], 0);
    EXPECT_EQ(p[3], 255);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTest, TwoContextsCoexist) {
    gl::HeadlessGl second;
    second.make_current();
    glClearColor(0, 0, 0, 0);
    gl_->make_current();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(EglErrorName, NamesCodes) {
    EXPECT_EQ(gl::egl_error_name(0x3009), "EGL_BAD_MATCH");
    EXPECT_EQ(gl::egl_error_name(0x3000), "EGL_SUCCESS");
    EXPECT_EQ(gl::egl_error_name(0x1234), "EGL error 0x1234");
}

}  // namespace
}  // namespace pv::render::test
