#include "desktop_events.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

namespace pv::app {

DesktopEvents* DesktopEvents::of(GLFWwindow* window) {
    return static_cast<DesktopEvents*>(glfwGetWindowUserPointer(window));
}

DesktopEvents::DesktopEvents(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
        DesktopEvent e;
        e.kind = DesktopEvent::Kind::kKey;
        e.code = key;
        e.down = action != GLFW_RELEASE;
        e.repeat = action == GLFW_REPEAT;
        e.mods = mods;
        e.time = glfwGetTime();
        of(w)->events_.push_back(e);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        DesktopEvent e;
        e.kind = DesktopEvent::Kind::kButton;
        e.code = button;
        e.down = action == GLFW_PRESS;
        e.mods = mods;
        glfwGetCursorPos(w, &e.value.x, &e.value.y);
        e.time = glfwGetTime();
        of(w)->events_.push_back(e);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        DesktopEvent e;
        e.kind = DesktopEvent::Kind::kCursor;
        e.value = {x, y};
        e.time = glfwGetTime();
        of(w)->events_.push_back(e);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double dx, double dy) {
        DesktopEvent e;
        e.kind = DesktopEvent::Kind::kScroll;
        e.value = {dx, dy};
        // The wheel's modifiers are the keys held now (GLFW's scroll callback has none).
        if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
            glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
            e.mods |= GLFW_MOD_SHIFT;
        if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
            glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
            e.mods |= GLFW_MOD_CONTROL;
        if (glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS)
            e.mods |= GLFW_MOD_ALT;
        e.time = glfwGetTime();
        of(w)->events_.push_back(e);
    });
}

DesktopEvents::~DesktopEvents() {
    glfwSetKeyCallback(window_, nullptr);
    glfwSetMouseButtonCallback(window_, nullptr);
    glfwSetCursorPosCallback(window_, nullptr);
    glfwSetScrollCallback(window_, nullptr);
    glfwSetWindowUserPointer(window_, nullptr);
}

std::vector<DesktopEvent> DesktopEvents::take() {
    std::vector<DesktopEvent> out;
    out.swap(events_);
    return out;
}

}  // namespace pv::app
