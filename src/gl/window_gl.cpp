#include "polyvox/gl/window_gl.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <stdexcept>

#include "polyvox/gl/gl_check.h"

namespace pv::gl {
namespace {

thread_local std::string last_glfw_error;

void on_glfw_error(int code, const char* description) {
    last_glfw_error = std::string(description) + " (GLFW error 0x" + std::to_string(code) + ")";
}

[[noreturn]] void throw_glfw(const char* call) {
    throw std::runtime_error(std::string(call) + " failed: " +
                             (last_glfw_error.empty() ? std::string("no GLFW message") : last_glfw_error));
}

}  // namespace

WindowGl::WindowGl(int width, int height, const std::string& title) {
    glfwSetErrorCallback(on_glfw_error);
    last_glfw_error.clear();
    if (glfwInit() != GLFW_TRUE) throw_glfw("glfwInit (is DISPLAY or WAYLAND_DISPLAY set?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        throw_glfw("glfwCreateWindow(OpenGL 4.5 core profile)");
    }
    make_current();
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw std::runtime_error("gladLoadGL failed to load OpenGL entry points through GLFW");
    }
    glfwSwapInterval(1);
    try {
        require_gl45_core();
    } catch (...) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw;
    }
}

WindowGl::~WindowGl() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void WindowGl::make_current() const { glfwMakeContextCurrent(window_); }
bool WindowGl::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void WindowGl::swap_buffers() const { glfwSwapBuffers(window_); }
void WindowGl::poll_events() const { glfwPollEvents(); }
void WindowGl::framebuffer_size(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace pv::gl
