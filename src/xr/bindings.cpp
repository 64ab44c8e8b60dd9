#include "polyvox/xr/bindings.h"

#include <array>
#include <cassert>

namespace pv::xr {
namespace {

constexpr std::array<ActionInfo, kActionCount> kActions{{
    {ActionId::kTrigger, "trigger", "Paint (trigger)", ActionKind::kFloat},
    {ActionId::kTrackpadX, "trackpad_x", "Trackpad X", ActionKind::kFloat},
    {ActionId::kTrackpadY, "trackpad_y", "Trackpad Y", ActionKind::kFloat},
    {ActionId::kTrackpadClick, "trackpad_click", "Trackpad click", ActionKind::kBoolean},
    {ActionId::kTrackpadTouch, "trackpad_touch", "Trackpad touch", ActionKind::kBoolean},
    {ActionId::kGripClick, "grip_click", "Grab (grip)", ActionKind::kBoolean},
    {ActionId::kMenuClick, "menu_click", "Menu", ActionKind::kBoolean},
    {ActionId::kGripPose, "grip_pose", "input::Hand grip pose", ActionKind::kPose},
    {ActionId::kAimPose, "aim_pose", "input::Hand aim pose", ActionKind::kPose},
    {ActionId::kHaptic, "haptic", "Haptic pulse", ActionKind::kVibration},
}};

#define PV_BOTH(action, component)                                    \
    Binding{ActionId::action, "/user/hand/left" component}, Binding { \
        ActionId::action, "/user/hand/right" component                \
    }

// The reference controller: every action has its own component.
constexpr Binding kVive[] = {
    PV_BOTH(kTrigger, "/input/trigger/value"),
    PV_BOTH(kTrackpadX, "/input/trackpad/x"),
    PV_BOTH(kTrackpadY, "/input/trackpad/y"),
    PV_BOTH(kTrackpadClick, "/input/trackpad/click"),
    PV_BOTH(kTrackpadTouch, "/input/trackpad/touch"),
    PV_BOTH(kGripClick, "/input/squeeze/click"),
    PV_BOTH(kMenuClick, "/input/menu/click"),
    PV_BOTH(kGripPose, "/input/grip/pose"),
    PV_BOTH(kAimPose, "/input/aim/pose"),
    PV_BOTH(kHaptic, "/output/haptic"),
};

// Index: no trackpad click (its force, a float the runtime thresholds, stands in), squeeze is a value,
// and B is the menu button (system/click belongs to the runtime).
constexpr Binding kIndex[] = {
    PV_BOTH(kTrigger, "/input/trigger/value"),
    PV_BOTH(kTrackpadX, "/input/trackpad/x"),
    PV_BOTH(kTrackpadY, "/input/trackpad/y"),
    PV_BOTH(kTrackpadClick, "/input/trackpad/force"),
    PV_BOTH(kTrackpadTouch, "/input/trackpad/touch"),
    PV_BOTH(kGripClick, "/input/squeeze/value"),
    PV_BOTH(kMenuClick, "/input/b/click"),
    PV_BOTH(kGripPose, "/input/grip/pose"),
    PV_BOTH(kAimPose, "/input/aim/pose"),
    PV_BOTH(kHaptic, "/output/haptic"),
};

// Touch: the thumbstick plays the trackpad; menu is on the left only, B on the right.
constexpr Binding kTouch[] = {
    PV_BOTH(kTrigger, "/input/trigger/value"),
    PV_BOTH(kTrackpadX, "/input/thumbstick/x"),
    PV_BOTH(kTrackpadY, "/input/thumbstick/y"),
    PV_BOTH(kTrackpadClick, "/input/thumbstick/click"),
    PV_BOTH(kTrackpadTouch, "/input/thumbstick/touch"),
    PV_BOTH(kGripClick, "/input/squeeze/value"),
    Binding{ActionId::kMenuClick, "/user/hand/left/input/menu/click"},
    Binding{ActionId::kMenuClick, "/user/hand/right/input/b/click"},
    PV_BOTH(kGripPose, "/input/grip/pose"),
    PV_BOTH(kAimPose, "/input/aim/pose"),
    PV_BOTH(kHaptic, "/output/haptic"),
};

// The simple controller has select and menu only: select paints; there is no pad or grip.
constexpr Binding kSimple[] = {
    PV_BOTH(kTrigger, "/input/select/click"), PV_BOTH(kMenuClick, "/input/menu/click"),
    PV_BOTH(kGripPose, "/input/grip/pose"),   PV_BOTH(kAimPose, "/input/aim/pose"),
    PV_BOTH(kHaptic, "/output/haptic"),
};
#undef PV_BOTH

constexpr std::array<InteractionProfile, 4> kProfiles{{
    {"/interaction_profiles/htc/vive_controller", kVive},
    {"/interaction_profiles/valve/index_controller", kIndex},
    {"/interaction_profiles/oculus/touch_controller", kTouch},
    {"/interaction_profiles/khr/simple_controller", kSimple},
}};

}  // namespace

std::span<const ActionInfo> action_table() { return kActions; }

const ActionInfo& action_info(ActionId id) {
    const auto& info = kActions[static_cast<size_t>(id)];
    assert(info.id == id && "kActions must stay in ActionId order");
    return info;
}

std::span<const InteractionProfile> interaction_profiles() { return kProfiles; }

const InteractionProfile* find_profile(std::string_view path) {
    for (const auto& p : kProfiles)
        if (p.path == path) return &p;
    return nullptr;
}

std::vector<std::string_view> spec_components(std::string_view profile, std::string_view hand) {
    // OpenXR 1.0, section 6.4 "Interaction Profile Paths".
    const bool left = hand == "left";
    if (profile == "/interaction_profiles/khr/simple_controller")
        return {"/input/select/click", "/input/menu/click", "/input/grip/pose", "/input/aim/pose",
                "/output/haptic"};
    if (profile == "/interaction_profiles/htc/vive_controller")
        return {"/input/system/click",   "/input/squeeze/click", "/input/menu/click", "/input/trigger/click",
                "/input/trigger/value",  "/input/trackpad/x",    "/input/trackpad/y", "/input/trackpad/click",
                "/input/trackpad/touch", "/input/grip/pose",     "/input/aim/pose",   "/output/haptic"};
    if (profile == "/interaction_profiles/valve/index_controller")
        return {"/input/system/click",   "/input/system/touch",     "/input/a/click",
                "/input/a/touch",        "/input/b/click",          "/input/b/touch",
                "/input/squeeze/value",  "/input/squeeze/force",    "/input/trigger/click",
                "/input/trigger/value",  "/input/trigger/touch",    "/input/thumbstick/x",
                "/input/thumbstick/y",   "/input/thumbstick/click", "/input/thumbstick/touch",
                "/input/trackpad/x",     "/input/trackpad/y",       "/input/trackpad/force",
                "/input/trackpad/touch", "/input/grip/pose",        "/input/aim/pose",
                "/output/haptic"};
    if (profile == "/interaction_profiles/oculus/touch_controller") {
        std::vector<std::string_view> c = {
            "/input/squeeze/value",    "/input/trigger/value",   "/input/trigger/touch",
            "/input/thumbstick/x",     "/input/thumbstick/y",    "/input/thumbstick/click",
            "/input/thumbstick/touch", "/input/thumbrest/touch", "/input/grip/pose",
            "/input/aim/pose",         "/output/haptic"};
        const std::vector<std::string_view> side =
            left ? std::vector<std::string_view>{"/input/x/click", "/input/x/touch", "/input/y/click",
                                                 "/input/y/touch", "/input/menu/click"}
                 : std::vector<std::string_view>{"/input/a/click", "/input/a/touch", "/input/b/click",
                                                 "/input/b/touch", "/input/system/click"};
        c.insert(c.end(), side.begin(), side.end());
        return c;
    }
    return {};
}

}  // namespace pv::xr
