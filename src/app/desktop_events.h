// desktop_events.h — every key, button, wheel and cursor event of the desktop window, in order,
// from GLFW's callbacks: a press and release between two frames are both seen, whatever the frame
// rate (reading key states once a frame loses taps at low frame rates and doubles held ones).
// Install before ImGui's GLFW backend, which chains to these callbacks.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

struct GLFWwindow;

namespace pv::app {

struct DesktopEvent {
    enum class Kind : uint8_t { kKey, kButton, kCursor, kScroll } kind = Kind::kCursor;
    int code = 0;       // key: GLFW key; button: GLFW mouse button
    bool down = false;  // key/button: pressed (repeats count as pressed), else released
    bool repeat = false;
    int mods = 0;           // GLFW_MOD_* bits
    glm::dvec2 value{0.0};  // cursor: position (window pixels, top-left); scroll: offsets
    double time = 0.0;      // glfwGetTime() when it came
};

class DesktopEvents {
public:
    explicit DesktopEvents(GLFWwindow* window);
    ~DesktopEvents();
    DesktopEvents(const DesktopEvents&) = delete;
    DesktopEvents& operator=(const DesktopEvents&) = delete;

    // The events since the last call, oldest first.
    std::vector<DesktopEvent> take();
    bool pending() const { return !events_.empty(); }

private:
    static DesktopEvents* of(GLFWwindow* window);
    GLFWwindow* window_;
    std::vector<DesktopEvent> events_;
};

}  // namespace pv::app
