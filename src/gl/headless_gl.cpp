#include "polyvox/gl/headless_gl.h"

// glad's EGL header replaces <EGL/egl.h>; its loader dlopens libEGL, so client extensions
// (eglGetPlatformDisplayEXT, eglQueryDevicesEXT) are available before any display exists.
#include <glad/egl.h>
#include <glad/gl.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace pv::gl {
namespace {

[[noreturn]] void throw_egl(const char* call) {
    const EGLint code = eglGetError();
    throw std::runtime_error(std::string(call) + " failed: " + egl_error_name(code));
}

bool has_extension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const size_t len = std::strlen(name);
    for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + len, name)) {
        const bool starts = p == list || p[-1] == ' ';
        const bool ends = p[len] == '\0' || p[len] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

EGLDisplay try_initialize(EGLDisplay display, std::string& why) {
    if (display == EGL_NO_DISPLAY) {
        why = "eglGetPlatformDisplayEXT failed: " + egl_error_name(eglGetError());
        return EGL_NO_DISPLAY;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        why = "eglInitialize failed: " + egl_error_name(eglGetError());
        return EGL_NO_DISPLAY;
    }
    return display;
}

EGLDisplay open_surfaceless(const char* client_ext, std::string& why) {
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless") || eglGetPlatformDisplayEXT == nullptr) {
        why = "EGL_MESA_platform_surfaceless is not supported";
        return EGL_NO_DISPLAY;
    }
    return try_initialize(
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), why);
}

EGLDisplay open_device(const char* client_ext, std::string& why) {
    if (!has_extension(client_ext, "EGL_EXT_platform_device") || eglQueryDevicesEXT == nullptr) {
        why = "EGL_EXT_platform_device is not supported";
        return EGL_NO_DISPLAY;
    }
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) != EGL_TRUE || count <= 0) {
        why = "eglQueryDevicesEXT found no devices: " + egl_error_name(eglGetError());
        return EGL_NO_DISPLAY;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
        EGLDisplay display =
            try_initialize(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr), why);
        if (display != EGL_NO_DISPLAY) return display;
    }
    return EGL_NO_DISPLAY;
}

EGLConfig choose_config(EGLDisplay display) {
    // clang-format off
    const EGLint attribs[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_NONE,
    };
    // clang-format on
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (eglChooseConfig(display, attribs, &config, 1, &count) != EGL_TRUE) throw_egl("eglChooseConfig");
    if (count > 0) return config;
    // Rendering goes to FBOs, so a context without any config is just as good.
    if (has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
        return EGL_NO_CONFIG_KHR;
    }
    throw std::runtime_error("eglChooseConfig found no OpenGL config with 8-bit RGBA");
}

}  // namespace

std::string egl_error_name(int code) {
#define PV_EGL_ERROR(e) \
    { e, #e }
    static constexpr struct {
        EGLint code;
        const char* name;
    } kErrors[] = {
        PV_EGL_ERROR(EGL_SUCCESS),           PV_EGL_ERROR(EGL_NOT_INITIALIZED),
        PV_EGL_ERROR(EGL_BAD_ACCESS),        PV_EGL_ERROR(EGL_BAD_ALLOC),
        PV_EGL_ERROR(EGL_BAD_ATTRIBUTE),     PV_EGL_ERROR(EGL_BAD_CONFIG),
        PV_EGL_ERROR(EGL_BAD_CONTEXT),       PV_EGL_ERROR(EGL_BAD_CURRENT_SURFACE),
        PV_EGL_ERROR(EGL_BAD_DISPLAY),       PV_EGL_ERROR(EGL_BAD_MATCH),
        PV_EGL_ERROR(EGL_BAD_NATIVE_PIXMAP), PV_EGL_ERROR(EGL_BAD_NATIVE_WINDOW),
        PV_EGL_ERROR(EGL_BAD_PARAMETER),     PV_EGL_ERROR(EGL_BAD_SURFACE),
        PV_EGL_ERROR(EGL_CONTEXT_LOST),
    };
#undef PV_EGL_ERROR
    for (const auto& e : kErrors) {
        if (e.code == code) return e.name;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(code));
    return buf;
}

HeadlessGl::HeadlessGl() {
    if (gladLoaderLoadEGL(EGL_NO_DISPLAY) == 0) {
        throw std::runtime_error("gladLoaderLoadEGL failed: cannot load libEGL.so.1 (install libegl1)");
    }
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);

    std::string surfaceless_why, device_why;
    EGLDisplay display = open_surfaceless(client_ext, surfaceless_why);
    egl_platform_ = "surfaceless";
    if (display == EGL_NO_DISPLAY) {
        display = open_device(client_ext, device_why);
        egl_platform_ = "device";
    }
    if (display == EGL_NO_DISPLAY) {
        throw std::runtime_error("no headless EGL display: surfaceless: " + surfaceless_why +
                                 "; device: " + device_why);
    }
    display_ = display;
    // Reload now that a display exists, for its display extensions and real EGL version.
    gladLoaderLoadEGL(display);

    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw_egl("eglBindAPI(EGL_OPENGL_API)");
    const EGLConfig config = choose_config(display);
    // clang-format off
    const EGLint context_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4,
        EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    // clang-format on
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT) {
        // EGL_BAD_MATCH here usually means the driver has no 4.5 core profile.
        throw_egl("eglCreateContext(OpenGL 4.5 core profile)");
    }
    context_ = context;

    try {
        make_current();
        const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress));
        if (version == 0) throw std::runtime_error("gladLoadGL failed to load OpenGL entry points");
        gl_major_ = GLAD_VERSION_MAJOR(version);
        gl_minor_ = GLAD_VERSION_MINOR(version);
        gl_version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        gl_renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        GLint profile = 0;
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
        if (gl_major_ * 10 + gl_minor_ < 45 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
            throw std::runtime_error("OpenGL 4.5 core is required, got \"" + gl_version_ + "\" on " +
                                     gl_renderer_);
        }
    } catch (...) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        throw;
    }
}

HeadlessGl::~HeadlessGl() {
    EGLDisplay display = display_;
    EGLContext context = context_;
    if (eglGetCurrentContext() == context) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display, context);
    // No eglTerminate: the display is a per-process singleton that other HeadlessGl objects may share.
}

void HeadlessGl::make_current() const {
    // Needs EGL_KHR_surfaceless_context (Mesa has it): all drawing is to FBOs.
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
        throw_egl("eglMakeCurrent(EGL_NO_SURFACE)");
    }
}

}  // namespace pv::gl
