#pragma once

#include <string>

namespace pv::gl {

// An OpenGL 4.5 core context with no window and no X server: EGL on Mesa's surfaceless platform,
// or on an EGL device when surfaceless is unavailable. GL entry points are loaded with glad, so after
// construction code may include <glad/gl.h> and call GL on this thread. Rendering goes to FBOs.
class HeadlessGl {
public:
    // Throws std::runtime_error naming the failing EGL call and eglGetError, or the GL version found
    // when it is below 4.5 core.
    HeadlessGl();
    ~HeadlessGl();

    HeadlessGl(const HeadlessGl&) = delete;
    HeadlessGl& operator=(const HeadlessGl&) = delete;

    // Makes the context current on the calling thread (the constructor already did so on its own).
    void make_current() const;

    int gl_major() const { return gl_major_; }
    int gl_minor() const { return gl_minor_; }
    const std::string& gl_version() const { return gl_version_; }
    const std::string& gl_renderer() const { return gl_renderer_; }
    const std::string& egl_platform() const { return egl_platform_; }  // "surfaceless" or "device"

private:
    // EGLDisplay / EGLContext, kept opaque so this header does not pull in EGL's macros.
    void* display_ = nullptr;
    void* context_ = nullptr;
    int gl_major_ = 0;
    int gl_minor_ = 0;
    std::string gl_version_;
    std::string gl_renderer_;
    std::string egl_platform_;
};

// "EGL_BAD_MATCH" etc. for an eglGetError() code.
std::string egl_error_name(int code);

}  // namespace pv::gl
