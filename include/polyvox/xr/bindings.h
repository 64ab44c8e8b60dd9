// bindings.h — PolyVox's one action set and the bindings it suggests for each interaction profile.
// The HTC Vive controller is the reference; Valve Index, Oculus Touch and the KHR simple controller
// make other headsets work. Plain tables, so they can be checked without a runtime.
#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace pv::xr {

enum class ActionId : int {
    kTrigger,        // float: trigger value
    kTrackpadX,      // float: trackpad (or thumbstick) x
    kTrackpadY,      // float: trackpad (or thumbstick) y
    kTrackpadClick,  // boolean
    kTrackpadTouch,  // boolean
    kGripClick,      // boolean: squeeze
    kMenuClick,      // boolean
    kGripPose,       // pose
    kAimPose,        // pose
    kHaptic,         // vibration output
    kCount
};
inline constexpr int kActionCount = static_cast<int>(ActionId::kCount);

enum class ActionKind { kFloat, kBoolean, kPose, kVibration };

struct ActionInfo {
    ActionId id;
    std::string_view name;       // XrActionCreateInfo::actionName (lower case, '_' allowed)
    std::string_view localized;  // shown by runtimes in their binding UIs
    ActionKind kind;
};
// Every action, in ActionId order.
std::span<const ActionInfo> action_table();
const ActionInfo& action_info(ActionId id);

struct Binding {
    ActionId action;
    std::string_view path;  // full OpenXR binding path, "/user/hand/left/input/trigger/value"
};

struct InteractionProfile {
    std::string_view path;  // "/interaction_profiles/htc/vive_controller"
    std::span<const Binding> bindings;
};
// Vive first: runtimes that offer several pick by their own rules, but the reference comes first.
std::span<const InteractionProfile> interaction_profiles();
const InteractionProfile* find_profile(std::string_view path);

// The input/output component paths (after "/user/hand/<hand>") that the OpenXR 1.0 specification
// lists for `profile` and `hand` ("left" or "right"), e.g. "/input/trackpad/x"; empty for unknown.
std::vector<std::string_view> spec_components(std::string_view profile, std::string_view hand);

inline constexpr std::string_view kActionSetName = "polyvox";
inline constexpr std::string_view kLeftHandPath = "/user/hand/left";
inline constexpr std::string_view kRightHandPath = "/user/hand/right";

}  // namespace pv::xr
