// xr_session.h — PolyVox on an OpenXR runtime: instance (XR_KHR_opengl_enable), HMD system, stereo
// views, session, STAGE (or LOCAL) space, per-eye colour and depth swapchains, the action set, and
// the frame loop. Shaped like hello_xr: the app creates it from a GLX context, then per iteration
// calls poll_events() and, while running, begin_frame() .. end_frame(). After LOSS_PENDING the
// app destroys this runner and makes a new one (src/app/xr_mode.cpp).
//
// The OpenXR code never touches GL: it hands the swapchain images to the caller, who draws.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "polyvox/input/input_frame.h"
#include "polyvox/xr/session_state.h"

struct GLFWwindow;

namespace pv::xr {

// The GLX context the session renders with (XrGraphicsBindingOpenGLXlibKHR), as opaque values so
// this header pulls in neither Xlib nor GLX.
struct GlxContext {
    void* display = nullptr;     // Display*
    void* fbconfig = nullptr;    // GLXFBConfig
    unsigned long drawable = 0;  // GLXDrawable
    void* context = nullptr;     // GLXContext
    uint32_t visualid = 0;
    int gl_major = 0, gl_minor = 0;  // of the context, checked against the runtime's requirements
};

// From a GLFW window whose GLX context is current. Throws std::runtime_error when GLFW is not on
// X11/GLX or the FBConfig cannot be found.
GlxContext glx_context_from_glfw(GLFWwindow* window, int gl_major, int gl_minor);

struct XrSessionDesc {
    std::string app_name;       // empty: "PolyVox"
    float floor_offset = 0.0f;  // LOCAL only: eye height lifted to world y; 0: 1.6 m
    float near = 0.0f;          // 0: 0.05 m
    float far = 0.0f;           // 0: 100 m
    int max_eye_width = 0;      // 0: the runtime's recommended size; else scaled down to this width
    std::function<void(const std::string&)> log;  // each line of the lifecycle; empty: stderr
};

// One eye's image this frame: render into it with the given view, then return.
struct EyeImage {
    int eye = 0;                  // 0 left, 1 right
    uint32_t colour_texture = 0;  // GL_TEXTURE_2D from the colour swapchain
    uint32_t depth_texture = 0;   // from the depth swapchain; 0: none, bring your own
    int64_t colour_format = 0;    // GL internal format of colour_texture
    int64_t depth_format = 0;
    int width = 0, height = 0;
    input::Pose pose;            // T_world_eye
    glm::mat4 view{1.0f};        // T_eye_world
    glm::mat4 projection{1.0f};  // GL clip from eye (near, far as in the desc)
};

struct FrameBegin {
    bool ran = false;            // a frame began (the session is running): end_frame() must follow
    bool should_render = false;  // the runtime wants a picture and both views are tracked
    int64_t display_time_ns = 0;
};

class XrSessionRunner {
public:
    // Creates everything up to the swapchains. Throws XrError (with the failing call and the
    // result's name) or std::runtime_error; XrError::result() is XR_ERROR_RUNTIME_UNAVAILABLE or
    // XR_ERROR_RUNTIME_FAILURE when there is no usable runtime.
    XrSessionRunner(const GlxContext& gl, const XrSessionDesc& desc = {});
    ~XrSessionRunner();
    XrSessionRunner(const XrSessionRunner&) = delete;
    XrSessionRunner& operator=(const XrSessionRunner&) = delete;

    // Drains the runtime's events into the state machine and acts on them (begin, end, ...).
    void poll_events();
    // One frame, in the order hello_xr uses: begin_frame() (xrWaitFrame, xrBeginFrame, `input`
    // at the predicted display time with buttons when FOCUSED, the views); when should_render,
    // acquire_eye(e) and release_eye(e) for e = 0, 1 with the drawing in between; then
    // end_frame(), which submits the projection layer when both eyes were released (returns
    // whether it did) and no layer otherwise. begin_frame does nothing while not running.
    FrameBegin begin_frame(input::InputFrame& input);
    EyeImage acquire_eye(int eye);
    // The near and far planes of the eyes' projections and of the depth layer from now on (the
    // scene's size changes them frame by frame); 0 keeps the desc's.
    void set_clip_planes(float near, float far);
    void release_eye(int eye);
    bool end_frame();
    // Asks the runtime to end the session (STOPPING, then EXITING).
    void request_quit();
    // A short buzz; ignored when the session is not focused.
    void haptic_pulse(input::Hand hand, float amplitude, float seconds);

    const SessionStateMachine& state() const;
    bool exit_pending() const { return state().exit_pending(); }
    bool rebuild_pending() const { return state().rebuild_pending(); }
    bool running() const { return state().running(); }
    // "Monado 25.0.0, Remote HMD, 2 views 1440x1600, STAGE space, depth swapchains" etc.
    const std::string& summary() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pv::xr
