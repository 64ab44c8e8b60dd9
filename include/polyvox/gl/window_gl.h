// window_gl.h — an OpenGL 4.5 core context in a GLFW window: the desktop view and the XR mirror.
#pragma once

#include <string>

struct GLFWwindow;

namespace pv::gl {

class WindowGl {
public:
    // Throws std::runtime_error with GLFW's own message (no display, no 4.5 core profile, ...).
    WindowGl(int width, int height, const std::string& title);
    ~WindowGl();
    WindowGl(const WindowGl&) = delete;
    WindowGl& operator=(const WindowGl&) = delete;

    void make_current() const;
    bool should_close() const;
    void swap_buffers() const;
    void poll_events() const;
    void framebuffer_size(int& width, int& height) const;
    GLFWwindow* handle() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace pv::gl
