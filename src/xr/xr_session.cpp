// xr_session.cpp — the OpenXR program. Sections:
//   1. GLX handles from GLFW
//   2. creation: instance, system, session, space, swapchains, actions
//   3. events and the state machine
//   4. the frame: wait, begin, sync and locate, draw both eyes, end
//   5. haptics, teardown
#include "polyvox/xr/xr_session.h"

// X11 and GLX first: openxr_platform.h's Xlib binding names their types.
#include <GL/glx.h>
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
// GLFW's native accessors (glfw3native.h would also want the XRandR headers, which nothing else needs).
extern "C" {
Display* glfwGetX11Display(void);
GLXContext glfwGetGLXContext(GLFWwindow* window);
GLXWindow glfwGetGLXWindow(GLFWwindow* window);
}

#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "polyvox/xr/bindings.h"
#include "polyvox/xr/xr_check.h"
#include "polyvox/xr/xr_math.h"

namespace pv::xr {
namespace {

// GL internal formats, named here so this file needs no GL loader.
constexpr int64_t kGlRgba8 = 0x8058, kGlSrgb8Alpha8 = 0x8C43;
constexpr int64_t kGlDepth32f = 0x8CAC, kGlDepth24 = 0x81A6, kGlDepth24Stencil8 = 0x88F0, kGlDepth16 = 0x81A5;

template <typename T>
T xr_struct(XrStructureType type) {
    T value{};
    value.type = type;
    return value;
}

}  // namespace

// ---- 1. GLX handles from GLFW ---------------------------------------------------------------------

GlxContext glx_context_from_glfw(GLFWwindow* window, int gl_major, int gl_minor) {
    GlxContext out;
    Display* display = glfwGetX11Display();
    GLXContext context = glfwGetGLXContext(window);
    const GLXWindow drawable = glfwGetGLXWindow(window);
    if (display == nullptr || context == nullptr || drawable == 0)
        throw std::runtime_error(
            "the GLFW window has no X11 display or GLX context (XR_KHR_opengl_enable needs GLX)");
    int fbconfig_id = 0;
    if (glXQueryContext(display, context, GLX_FBCONFIG_ID, &fbconfig_id) != Success)
        throw std::runtime_error("glXQueryContext(GLX_FBCONFIG_ID) failed");
    const int attributes[] = {GLX_FBCONFIG_ID, fbconfig_id, None};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), attributes, &count);
    if (configs == nullptr || count < 1)
        throw std::runtime_error("glXChooseFBConfig found no FBConfig with the context's id " +
                                 std::to_string(fbconfig_id));
    out.fbconfig = configs[0];
    XFree(configs);
    XVisualInfo* visual = glXGetVisualFromFBConfig(display, static_cast<GLXFBConfig>(out.fbconfig));
    if (visual != nullptr) {
        out.visualid = static_cast<uint32_t>(visual->visualid);
        XFree(visual);
    }
    out.display = display;
    out.context = context;
    out.drawable = drawable;
    out.gl_major = gl_major;
    out.gl_minor = gl_minor;
    return out;
}

// ---- 2. creation ---------------------------------------------------------------------------------

struct XrSessionRunner::Impl {
    XrSessionDesc desc;
    float near_now = 0.0f, far_now = 0.0f;  // set_clip_planes; 0: the desc's
    std::function<void(const std::string&)> log;
    SessionStateMachine machine;

    XrInstance instance = XR_NULL_HANDLE;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XrSession session = XR_NULL_HANDLE;
    XrSpace app_space = XR_NULL_HANDLE;
    XrSpace view_space = XR_NULL_HANDLE;
    bool stage = false;
    glm::mat4 T_world_space{1.0f};
    bool has_depth_extension = false;

    struct Eye {
        XrSwapchain colour = XR_NULL_HANDLE, depth = XR_NULL_HANDLE;
        std::vector<XrSwapchainImageOpenGLKHR> colour_images, depth_images;
        int width = 0, height = 0;
    };
    std::array<Eye, 2> eyes;
    int64_t colour_format = 0, depth_format = 0;
    std::vector<XrView> views;

    XrActionSet action_set = XR_NULL_HANDLE;
    std::array<XrAction, kActionCount> actions{};
    std::array<XrPath, input::kHandCount> hand_paths{};
    std::array<XrSpace, input::kHandCount> grip_spaces{}, aim_spaces{};
    std::array<std::string, input::kHandCount> profiles;

    uint64_t frame_count = 0;
    std::string summary;

    // The open frame (between begin_frame and end_frame).
    XrFrameState frame_state{};
    bool frame_open = false;
    bool views_valid = false;
    int eyes_released = 0;
    std::array<XrCompositionLayerProjectionView, 2> layer_views{};
    std::array<XrCompositionLayerDepthInfoKHR, 2> depth_infos{};

    explicit Impl(const XrSessionDesc& d)
        : desc(d),
          log(d.log ? d.log : [](const std::string& line) { std::cerr << "[xr] " << line << '\n'; }),
          machine(log) {}

    XrResult check(XrResult r, const char* call, const char* file, int line) const {
        return check_xr(instance, r, call, file, line);
    }
#define PV_XR(call) check((call), #call, __FILE__, __LINE__)

    XrPath path(std::string_view text) const {
        XrPath p = XR_NULL_PATH;
        PV_XR(xrStringToPath(instance, std::string(text).c_str(), &p));
        return p;
    }
    std::string path_text(XrPath p) const {
        if (p == XR_NULL_PATH) return "(none)";
        char buffer[XR_MAX_PATH_LENGTH] = {};
        uint32_t n = 0;
        PV_XR(xrPathToString(instance, p, sizeof buffer, &n, buffer));
        return buffer;
    }

    void create_instance() {
        uint32_t count = 0;
        // The first call fails with RUNTIME_UNAVAILABLE when no runtime is installed; report that as such.
        PV_CHECK_XR(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr));
        std::vector<XrExtensionProperties> extensions(
            count, xr_struct<XrExtensionProperties>(XR_TYPE_EXTENSION_PROPERTIES));
        PV_CHECK_XR(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data()));
        bool has_gl = false;
        for (const auto& e : extensions) {
            if (std::strcmp(e.extensionName, XR_KHR_OPENGL_ENABLE_EXTENSION_NAME) == 0) has_gl = true;
            if (std::strcmp(e.extensionName, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME) == 0)
                has_depth_extension = true;
        }
        if (!has_gl)
            throw XrError(XR_ERROR_EXTENSION_NOT_PRESENT,
                          "the OpenXR runtime does not offer " XR_KHR_OPENGL_ENABLE_EXTENSION_NAME
                          ", which PolyVox renders with");
        std::vector<const char*> enabled = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME};
        if (has_depth_extension) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);

        auto info = xr_struct<XrInstanceCreateInfo>(XR_TYPE_INSTANCE_CREATE_INFO);
        const std::string name = desc.app_name.empty() ? "PolyVox" : desc.app_name;
        std::strncpy(info.applicationInfo.applicationName, name.c_str(), XR_MAX_APPLICATION_NAME_SIZE - 1);
        std::strncpy(info.applicationInfo.engineName, "PolyVox", XR_MAX_ENGINE_NAME_SIZE - 1);
        info.applicationInfo.applicationVersion = 1;
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
        info.enabledExtensionCount = static_cast<uint32_t>(enabled.size());
        info.enabledExtensionNames = enabled.data();
        PV_CHECK_XR(xrCreateInstance(&info, &instance));

        auto props = xr_struct<XrInstanceProperties>(XR_TYPE_INSTANCE_PROPERTIES);
        PV_XR(xrGetInstanceProperties(instance, &props));
        summary = std::string(props.runtimeName) + " " + version_text(props.runtimeVersion);
        log("instance on " + summary + (has_depth_extension ? ", with " : ", without ") +
            XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
    }

    void create_system(const GlxContext& gl) {
        auto get = xr_struct<XrSystemGetInfo>(XR_TYPE_SYSTEM_GET_INFO);
        get.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        PV_XR(xrGetSystem(instance, &get, &system));
        auto props = xr_struct<XrSystemProperties>(XR_TYPE_SYSTEM_PROPERTIES);
        PV_XR(xrGetSystemProperties(instance, system, &props));
        summary += std::string(", ") + props.systemName;

        // The spec requires this call before xrCreateSession, and the context must meet it.
        PFN_xrGetOpenGLGraphicsRequirementsKHR get_requirements = nullptr;
        PV_XR(xrGetInstanceProcAddr(instance, "xrGetOpenGLGraphicsRequirementsKHR",
                                    reinterpret_cast<PFN_xrVoidFunction*>(&get_requirements)));
        auto req = xr_struct<XrGraphicsRequirementsOpenGLKHR>(XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR);
        PV_XR(get_requirements(instance, system, &req));
        const XrVersion have = XR_MAKE_VERSION(gl.gl_major, gl.gl_minor, 0);
        if (have < req.minApiVersionSupported)
            throw std::runtime_error("the OpenXR runtime needs OpenGL " +
                                     version_text(req.minApiVersionSupported) + " or newer; the context is " +
                                     version_text(have));
        log("system " + std::string(props.systemName) + "; OpenGL " + version_text(have) +
            " meets the runtime's " + version_text(req.minApiVersionSupported) + ".." +
            version_text(req.maxApiVersionSupported));

        uint32_t count = 0;
        PV_XR(xrEnumerateViewConfigurations(instance, system, 0, &count, nullptr));
        std::vector<XrViewConfigurationType> configs(count);
        PV_XR(xrEnumerateViewConfigurations(instance, system, count, &count, configs.data()));
        if (std::find(configs.begin(), configs.end(), XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) ==
            configs.end())
            throw std::runtime_error("the OpenXR system has no primary stereo view configuration");
    }

    void create_session(const GlxContext& gl) {
        auto binding = xr_struct<XrGraphicsBindingOpenGLXlibKHR>(XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR);
        binding.xDisplay = static_cast<Display*>(gl.display);
        binding.visualid = gl.visualid;
        binding.glxFBConfig = static_cast<GLXFBConfig>(gl.fbconfig);
        binding.glxDrawable = gl.drawable;
        binding.glxContext = static_cast<GLXContext>(gl.context);
        auto info = xr_struct<XrSessionCreateInfo>(XR_TYPE_SESSION_CREATE_INFO);
        info.next = &binding;
        info.systemId = system;
        PV_XR(xrCreateSession(instance, &info, &session));
    }

    void create_spaces() {
        uint32_t count = 0;
        PV_XR(xrEnumerateReferenceSpaces(session, 0, &count, nullptr));
        std::vector<XrReferenceSpaceType> spaces(count);
        PV_XR(xrEnumerateReferenceSpaces(session, count, &count, spaces.data()));
        stage = std::find(spaces.begin(), spaces.end(), XR_REFERENCE_SPACE_TYPE_STAGE) != spaces.end();
        auto info = xr_struct<XrReferenceSpaceCreateInfo>(XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
        info.poseInReferenceSpace.orientation.w = 1.0f;
        info.referenceSpaceType = stage ? XR_REFERENCE_SPACE_TYPE_STAGE : XR_REFERENCE_SPACE_TYPE_LOCAL;
        PV_XR(xrCreateReferenceSpace(session, &info, &app_space));
        const float floor = desc.floor_offset > 0.0f ? desc.floor_offset : 1.6f;
        T_world_space = world_from_space(stage, floor);
        info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
        PV_XR(xrCreateReferenceSpace(session, &info, &view_space));
        summary +=
            stage ? ", STAGE space" : ", LOCAL space (no STAGE; floor " + std::to_string(floor) + " m below)";
        log(stage ? "reference space STAGE"
                  : "reference space LOCAL: the runtime has no STAGE; floor offset " + std::to_string(floor) +
                        " m");
    }

    int64_t pick_format(const std::vector<int64_t>& offered, std::initializer_list<int64_t> wanted,
                        const char* what) const {
        for (int64_t w : wanted)
            if (std::find(offered.begin(), offered.end(), w) != offered.end()) return w;
        throw std::runtime_error(std::string("the OpenXR runtime offers no ") + what +
                                 " swapchain format PolyVox can use");
    }

    std::vector<XrSwapchainImageOpenGLKHR> images_of(XrSwapchain chain) const {
        uint32_t count = 0;
        PV_XR(xrEnumerateSwapchainImages(chain, 0, &count, nullptr));
        std::vector<XrSwapchainImageOpenGLKHR> images(
            count, xr_struct<XrSwapchainImageOpenGLKHR>(XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR));
        PV_XR(xrEnumerateSwapchainImages(chain, count, &count,
                                         reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())));
        return images;
    }

    void create_swapchains() {
        uint32_t count = 0;
        PV_XR(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO,
                                                0, &count, nullptr));
        std::vector<XrViewConfigurationView> config_views(
            count, xr_struct<XrViewConfigurationView>(XR_TYPE_VIEW_CONFIGURATION_VIEW));
        PV_XR(xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO,
                                                count, &count, config_views.data()));
        if (count != 2)
            throw std::runtime_error("primary stereo has " + std::to_string(count) + " views, not 2");
        views.assign(count, xr_struct<XrView>(XR_TYPE_VIEW));

        PV_XR(xrEnumerateSwapchainFormats(session, 0, &count, nullptr));
        std::vector<int64_t> formats(count);
        PV_XR(xrEnumerateSwapchainFormats(session, count, &count, formats.data()));
        // sRGB: the renderer writes display-ready (gamma-encoded) colour, as into its PNGs.
        colour_format = pick_format(formats, {kGlSrgb8Alpha8, kGlRgba8}, "RGBA8 colour");
        const bool depth_ok =
            has_depth_extension && std::any_of(formats.begin(), formats.end(), [](int64_t f) {
                return f == kGlDepth32f || f == kGlDepth24 || f == kGlDepth24Stencil8 || f == kGlDepth16;
            });
        if (depth_ok)
            depth_format =
                pick_format(formats, {kGlDepth32f, kGlDepth24, kGlDepth24Stencil8, kGlDepth16}, "depth");

        for (int e = 0; e < 2; ++e) {
            Eye& eye = eyes[e];
            eye.width = static_cast<int>(config_views[e].recommendedImageRectWidth);
            eye.height = static_cast<int>(config_views[e].recommendedImageRectHeight);
            if (desc.max_eye_width > 0 && eye.width > desc.max_eye_width) {
                eye.height = std::max(1, eye.height * desc.max_eye_width / eye.width);
                eye.width = desc.max_eye_width;
            }
            auto info = xr_struct<XrSwapchainCreateInfo>(XR_TYPE_SWAPCHAIN_CREATE_INFO);
            info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT |
                              XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT;
            info.format = colour_format;
            info.sampleCount = 1;
            info.width = static_cast<uint32_t>(eye.width);
            info.height = static_cast<uint32_t>(eye.height);
            info.faceCount = 1;
            info.arraySize = 1;
            info.mipCount = 1;
            PV_XR(xrCreateSwapchain(session, &info, &eye.colour));
            eye.colour_images = images_of(eye.colour);
            if (depth_format != 0) {
                info.usageFlags = XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
                info.format = depth_format;
                PV_XR(xrCreateSwapchain(session, &info, &eye.depth));
                eye.depth_images = images_of(eye.depth);
            }
        }
        summary += ", 2 views " + std::to_string(eyes[0].width) + "x" + std::to_string(eyes[0].height) +
                   (depth_format ? ", depth swapchains" : ", no depth swapchains");
        log("swapchains: 2 x " + std::to_string(eyes[0].width) + "x" + std::to_string(eyes[0].height) +
            " colour format 0x" +
            [&] {
                char b[16];
                std::snprintf(b, sizeof b, "%llX", static_cast<unsigned long long>(colour_format));
                return std::string(b);
            }() +
            (depth_format ? ", depth swapchains too" : ", no depth swapchains"));
    }

    void create_actions() {
        auto set_info = xr_struct<XrActionSetCreateInfo>(XR_TYPE_ACTION_SET_CREATE_INFO);
        std::strncpy(set_info.actionSetName, std::string(kActionSetName).c_str(),
                     XR_MAX_ACTION_SET_NAME_SIZE - 1);
        std::strncpy(set_info.localizedActionSetName, "PolyVox painting",
                     XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE - 1);
        PV_XR(xrCreateActionSet(instance, &set_info, &action_set));
        hand_paths = {path(kLeftHandPath), path(kRightHandPath)};

        for (const ActionInfo& a : action_table()) {
            auto info = xr_struct<XrActionCreateInfo>(XR_TYPE_ACTION_CREATE_INFO);
            switch (a.kind) {
                case ActionKind::kFloat:
                    info.actionType = XR_ACTION_TYPE_FLOAT_INPUT;
                    break;
                case ActionKind::kBoolean:
                    info.actionType = XR_ACTION_TYPE_BOOLEAN_INPUT;
                    break;
                case ActionKind::kPose:
                    info.actionType = XR_ACTION_TYPE_POSE_INPUT;
                    break;
                case ActionKind::kVibration:
                    info.actionType = XR_ACTION_TYPE_VIBRATION_OUTPUT;
                    break;
            }
            std::strncpy(info.actionName, std::string(a.name).c_str(), XR_MAX_ACTION_NAME_SIZE - 1);
            std::strncpy(info.localizedActionName, std::string(a.localized).c_str(),
                         XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
            info.countSubactionPaths = input::kHandCount;
            info.subactionPaths = hand_paths.data();
            PV_XR(xrCreateAction(action_set, &info, &actions[static_cast<int>(a.id)]));
        }

        for (const InteractionProfile& profile : interaction_profiles()) {
            std::vector<XrActionSuggestedBinding> suggested;
            for (const Binding& b : profile.bindings)
                suggested.push_back({actions[static_cast<int>(b.action)], path(b.path)});
            auto info = xr_struct<XrInteractionProfileSuggestedBinding>(
                XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING);
            info.interactionProfile = path(profile.path);
            info.countSuggestedBindings = static_cast<uint32_t>(suggested.size());
            info.suggestedBindings = suggested.data();
            // A runtime that does not know a profile rejects it with PATH_UNSUPPORTED; the rest still apply.
            const XrResult r = xrSuggestInteractionProfileBindings(instance, &info);
            if (r == XR_ERROR_PATH_UNSUPPORTED) {
                log("runtime does not support " + std::string(profile.path) + "; its bindings are skipped");
                continue;
            }
            check(r, "xrSuggestInteractionProfileBindings", __FILE__, __LINE__);
        }

        for (int h = 0; h < input::kHandCount; ++h) {
            auto info = xr_struct<XrActionSpaceCreateInfo>(XR_TYPE_ACTION_SPACE_CREATE_INFO);
            info.poseInActionSpace.orientation.w = 1.0f;
            info.subactionPath = hand_paths[h];
            info.action = actions[static_cast<int>(ActionId::kGripPose)];
            PV_XR(xrCreateActionSpace(session, &info, &grip_spaces[h]));
            info.action = actions[static_cast<int>(ActionId::kAimPose)];
            PV_XR(xrCreateActionSpace(session, &info, &aim_spaces[h]));
        }
        auto attach = xr_struct<XrSessionActionSetsAttachInfo>(XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO);
        attach.countActionSets = 1;
        attach.actionSets = &action_set;
        PV_XR(xrAttachSessionActionSets(session, &attach));
    }

    // ---- 3. events ---------------------------------------------------------------------------------

    void act(SessionAction action) {
        switch (action) {
            case SessionAction::kBegin: {
                auto info = xr_struct<XrSessionBeginInfo>(XR_TYPE_SESSION_BEGIN_INFO);
                info.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                PV_XR(xrBeginSession(session, &info));
                log("session begun");
                break;
            }
            case SessionAction::kEnd:
                PV_XR(xrEndSession(session));
                log("session ended");
                break;
            case SessionAction::kRequestExit:
                PV_XR(xrRequestExitSession(session));
                log("exit requested from the runtime");
                break;
            case SessionAction::kRebuild:
                log("the session is lost; it will be built again");
                break;
            case SessionAction::kExit:
                log("leaving the frame loop");
                break;
            case SessionAction::kNone:
                break;
        }
    }

    void report_profiles() {
        for (int h = 0; h < input::kHandCount; ++h) {
            auto state = xr_struct<XrInteractionProfileState>(XR_TYPE_INTERACTION_PROFILE_STATE);
            PV_XR(xrGetCurrentInteractionProfile(session, hand_paths[h], &state));
            const std::string now = path_text(state.interactionProfile);
            if (now != profiles[h])
                log(std::string(to_string(static_cast<input::Hand>(h))) + " hand profile: " + now);
            profiles[h] = now;
        }
    }

    void poll_events() {
        for (;;) {
            auto event = xr_struct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
            const XrResult r = PV_XR(xrPollEvent(instance, &event));
            if (r == XR_EVENT_UNAVAILABLE) return;
            switch (event.type) {
                case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
                    const auto& changed = *reinterpret_cast<const XrEventDataSessionStateChanged*>(&event);
                    act(machine.on_state_changed(changed.state));
                    break;
                }
                case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
                    act(machine.on_instance_loss_pending());
                    break;
                case XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED:
                    report_profiles();
                    break;
                case XR_TYPE_EVENT_DATA_EVENTS_LOST:
                    log("the runtime dropped events");
                    break;
                default:
                    break;
            }
        }
    }

    // ---- 4. the frame ------------------------------------------------------------------------------

    float get_float(ActionId id, int hand, bool* active = nullptr) const {
        auto info = xr_struct<XrActionStateGetInfo>(XR_TYPE_ACTION_STATE_GET_INFO);
        info.action = actions[static_cast<int>(id)];
        info.subactionPath = hand_paths[hand];
        auto state = xr_struct<XrActionStateFloat>(XR_TYPE_ACTION_STATE_FLOAT);
        PV_XR(xrGetActionStateFloat(session, &info, &state));
        if (active) *active = state.isActive == XR_TRUE;
        return state.isActive ? state.currentState : 0.0f;
    }
    bool get_bool(ActionId id, int hand) const {
        auto info = xr_struct<XrActionStateGetInfo>(XR_TYPE_ACTION_STATE_GET_INFO);
        info.action = actions[static_cast<int>(id)];
        info.subactionPath = hand_paths[hand];
        auto state = xr_struct<XrActionStateBoolean>(XR_TYPE_ACTION_STATE_BOOLEAN);
        PV_XR(xrGetActionStateBoolean(session, &info, &state));
        return state.isActive && state.currentState;
    }
    bool locate(XrSpace space, XrTime time, input::Pose& out) const {
        auto location = xr_struct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
        PV_XR(xrLocateSpace(space, app_space, time, &location));
        const bool valid = pose_valid(location.locationFlags);
        if (valid) out = to_world(T_world_space, location.pose);
        return valid;
    }

    void read_input(XrTime time, input::InputFrame& input) {
        input.source = input::InputSource::kOpenXr;
        input.time_ns = time;
        input.frame = frame_count;
        input.focused = machine.input_allowed();
        input.head_valid = locate(view_space, time, input.head);
        if (input.focused) {
            XrActiveActionSet active{};
            active.actionSet = action_set;
            active.subactionPath = XR_NULL_PATH;
            auto sync = xr_struct<XrActionsSyncInfo>(XR_TYPE_ACTIONS_SYNC_INFO);
            sync.countActiveActionSets = 1;
            sync.activeActionSets = &active;
            const XrResult r = PV_XR(xrSyncActions(session, &sync));
            input.focused = r != XR_SESSION_NOT_FOCUSED;
        }
        for (int h = 0; h < input::kHandCount; ++h) {
            input::HandInput& hand = input.hands[h];
            hand = input::HandInput{};
            // Poses are located at the predicted display time whatever the focus; an invalid pose keeps
            // its flag false, which pauses a stroke rather than painting at a stale position.
            hand.grip_valid = locate(grip_spaces[h], time, hand.grip);
            hand.aim_valid = locate(aim_spaces[h], time, hand.aim);
            if (!input.focused) continue;
            hand.trigger = get_float(ActionId::kTrigger, h, &hand.active);
            hand.trackpad = {get_float(ActionId::kTrackpadX, h), get_float(ActionId::kTrackpadY, h)};
            hand.trackpad_click = get_bool(ActionId::kTrackpadClick, h);
            hand.trackpad_touch = get_bool(ActionId::kTrackpadTouch, h);
            hand.grip_click = get_bool(ActionId::kGripClick, h);
            hand.menu_click = get_bool(ActionId::kMenuClick, h);
        }
    }

    // The frame in four calls, as hello_xr splits it: begin (wait, begin, input at the predicted
    // time, views), then per eye acquire and release, then end (the layer, or none).
    FrameBegin begin_frame(input::InputFrame& input) {
        FrameBegin info;
        frame_open = false;
        eyes_released = 0;
        if (!machine.frames_allowed()) return info;
        auto wait_info = xr_struct<XrFrameWaitInfo>(XR_TYPE_FRAME_WAIT_INFO);
        frame_state = xr_struct<XrFrameState>(XR_TYPE_FRAME_STATE);
        PV_XR(xrWaitFrame(session, &wait_info, &frame_state));
        auto begin_info = xr_struct<XrFrameBeginInfo>(XR_TYPE_FRAME_BEGIN_INFO);
        PV_XR(xrBeginFrame(session, &begin_info));
        frame_open = true;
        info.ran = true;
        info.display_time_ns = frame_state.predictedDisplayTime;
        read_input(frame_state.predictedDisplayTime, input);
        ++frame_count;
        views_valid = false;
        if (frame_state.shouldRender) {
            auto locate_info = xr_struct<XrViewLocateInfo>(XR_TYPE_VIEW_LOCATE_INFO);
            locate_info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
            locate_info.displayTime = frame_state.predictedDisplayTime;
            locate_info.space = app_space;
            auto view_state = xr_struct<XrViewState>(XR_TYPE_VIEW_STATE);
            uint32_t count = 0;
            PV_XR(xrLocateViews(session, &locate_info, &view_state, static_cast<uint32_t>(views.size()),
                                &count, views.data()));
            views_valid = pose_valid(view_state.viewStateFlags);
        }
        info.should_render = views_valid;
        return info;
    }

    float near_plane() const { return near_now > 0.0f ? near_now : desc.near > 0.0f ? desc.near : 0.05f; }
    float far_plane() const {
        const float far = far_now > 0.0f ? far_now : desc.far > 0.0f ? desc.far : 100.0f;
        return std::max(far, 2.0f * near_plane());
    }

    EyeImage acquire_eye(int e) {
        if (!frame_open || !views_valid || e < 0 || e > 1)
            throw std::logic_error(
                "acquire_eye: no frame that wants a picture is open (call begin_frame first)");
        Eye& eye = eyes[e];
        EyeImage image;
        image.eye = e;
        image.width = eye.width;
        image.height = eye.height;
        image.colour_format = colour_format;
        image.depth_format = depth_format;
        image.pose = to_world(T_world_space, views[e].pose);
        image.view = glm::inverse(input::to_matrix(image.pose));
        image.projection = projection_from_fov(views[e].fov, near_plane(), far_plane());

        uint32_t colour_index = 0, depth_index = 0;
        auto acquire = xr_struct<XrSwapchainImageAcquireInfo>(XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO);
        auto wait = xr_struct<XrSwapchainImageWaitInfo>(XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO);
        wait.timeout = XR_INFINITE_DURATION;
        PV_XR(xrAcquireSwapchainImage(eye.colour, &acquire, &colour_index));
        PV_XR(xrWaitSwapchainImage(eye.colour, &wait));
        image.colour_texture = eye.colour_images[colour_index].image;
        if (eye.depth != XR_NULL_HANDLE) {
            PV_XR(xrAcquireSwapchainImage(eye.depth, &acquire, &depth_index));
            PV_XR(xrWaitSwapchainImage(eye.depth, &wait));
            image.depth_texture = eye.depth_images[depth_index].image;
        }
        return image;
    }

    void release_eye(int e) {
        Eye& eye = eyes[e];
        auto release = xr_struct<XrSwapchainImageReleaseInfo>(XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO);
        PV_XR(xrReleaseSwapchainImage(eye.colour, &release));
        if (eye.depth != XR_NULL_HANDLE) PV_XR(xrReleaseSwapchainImage(eye.depth, &release));

        auto& lv = layer_views[e];
        lv = xr_struct<XrCompositionLayerProjectionView>(XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW);
        lv.pose = views[e].pose;
        lv.fov = views[e].fov;
        lv.subImage.swapchain = eye.colour;
        lv.subImage.imageRect = {{0, 0}, {eye.width, eye.height}};
        if (eye.depth != XR_NULL_HANDLE) {
            auto& d = depth_infos[e];
            d = xr_struct<XrCompositionLayerDepthInfoKHR>(XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR);
            d.subImage.swapchain = eye.depth;
            d.subImage.imageRect = lv.subImage.imageRect;
            d.minDepth = 0.0f;
            d.maxDepth = 1.0f;
            d.nearZ = near_plane();
            d.farZ = far_plane();
            lv.next = &d;
        }
        ++eyes_released;
    }

    // Submits the projection layer when both eyes were drawn, no layer otherwise (a frame the
    // runtime did not want drawn must still be ended).
    bool end_frame() {
        if (!frame_open) return false;
        frame_open = false;
        const bool submit = views_valid && eyes_released == 2;
        auto layer = xr_struct<XrCompositionLayerProjection>(XR_TYPE_COMPOSITION_LAYER_PROJECTION);
        layer.space = app_space;
        layer.viewCount = 2;
        layer.views = layer_views.data();
        const XrCompositionLayerBaseHeader* layers[] = {
            reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
        auto end = xr_struct<XrFrameEndInfo>(XR_TYPE_FRAME_END_INFO);
        end.displayTime = frame_state.predictedDisplayTime;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        end.layerCount = submit ? 1 : 0;
        end.layers = submit ? layers : nullptr;
        PV_XR(xrEndFrame(session, &end));
        return submit;
    }

    // ---- 5. haptics, teardown ----------------------------------------------------------------------

    void haptic_pulse(input::Hand hand, float amplitude, float seconds) {
        if (!machine.input_allowed()) return;
        auto vibration = xr_struct<XrHapticVibration>(XR_TYPE_HAPTIC_VIBRATION);
        vibration.amplitude = std::clamp(amplitude, 0.0f, 1.0f);
        vibration.duration = static_cast<XrDuration>(seconds * 1e9);
        vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
        auto info = xr_struct<XrHapticActionInfo>(XR_TYPE_HAPTIC_ACTION_INFO);
        info.action = actions[static_cast<int>(ActionId::kHaptic)];
        info.subactionPath = hand_paths[static_cast<int>(hand)];
        PV_XR(xrApplyHapticFeedback(session, &info, reinterpret_cast<const XrHapticBaseHeader*>(&vibration)));
    }

    ~Impl() {
        // Destroying the instance destroys every child handle; sessions first keeps runtimes calm.
        if (session != XR_NULL_HANDLE) {
            if (machine.running()) xrEndSession(session);
            for (Eye& eye : eyes) {
                if (eye.colour != XR_NULL_HANDLE) xrDestroySwapchain(eye.colour);
                if (eye.depth != XR_NULL_HANDLE) xrDestroySwapchain(eye.depth);
            }
            xrDestroySession(session);
        }
        if (instance != XR_NULL_HANDLE) xrDestroyInstance(instance);
    }
#undef PV_XR
};

XrSessionRunner::XrSessionRunner(const GlxContext& gl, const XrSessionDesc& desc)
    : impl_(std::make_unique<Impl>(desc)) {
    impl_->create_instance();
    impl_->create_system(gl);
    impl_->create_session(gl);
    impl_->create_spaces();
    impl_->create_swapchains();
    impl_->create_actions();
    impl_->log("ready: " + impl_->summary);
}

XrSessionRunner::~XrSessionRunner() = default;

void XrSessionRunner::poll_events() { impl_->poll_events(); }

FrameBegin XrSessionRunner::begin_frame(input::InputFrame& input) { return impl_->begin_frame(input); }
EyeImage XrSessionRunner::acquire_eye(int eye) { return impl_->acquire_eye(eye); }
void XrSessionRunner::set_clip_planes(float near, float far) {
    impl_->near_now = near;
    impl_->far_now = far;
}
void XrSessionRunner::release_eye(int eye) { impl_->release_eye(eye); }
bool XrSessionRunner::end_frame() { return impl_->end_frame(); }

void XrSessionRunner::request_quit() { impl_->act(impl_->machine.request_quit()); }

void XrSessionRunner::haptic_pulse(input::Hand hand, float amplitude, float seconds) {
    impl_->haptic_pulse(hand, amplitude, seconds);
}

const SessionStateMachine& XrSessionRunner::state() const { return impl_->machine; }
const std::string& XrSessionRunner::summary() const { return impl_->summary; }

}  // namespace pv::xr
