#include "polyvox/xr/bindings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace {

using pv::xr::ActionId;

std::string hand_of(std::string_view path) {
    if (path.starts_with("/user/hand/left/")) return "left";
    if (path.starts_with("/user/hand/right/")) return "right";
    return "";
}

TEST(Bindings, ActionTableIsInIdOrderWithValidNames) {
    const auto actions = pv::xr::action_table();
    ASSERT_EQ(actions.size(), size_t(pv::xr::kActionCount));
    for (size_t i = 0; i < actions.size(); ++i) {
        EXPECT_EQ(int(actions[i].id), int(i));
        for (char c : actions[i].name)
            EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_' || (c >= '0' && c <= '9')) << actions[i].name;
    }
}

TEST(Bindings, TheFourProfilesAreSuggestedViveFirst) {
    const auto profiles = pv::xr::interaction_profiles();
    ASSERT_EQ(profiles.size(), 4u);
    EXPECT_EQ(profiles[0].path, "/interaction_profiles/htc/vive_controller");
    EXPECT_NE(pv::xr::find_profile("/interaction_profiles/valve/index_controller"), nullptr);
    EXPECT_NE(pv::xr::find_profile("/interaction_profiles/oculus/touch_controller"), nullptr);
    EXPECT_NE(pv::xr::find_profile("/interaction_profiles/khr/simple_controller"), nullptr);
    EXPECT_EQ(pv::xr::find_profile("/interaction_profiles/none"), nullptr);
}

// Every binding names a component the specification lists for that profile and hand, so a
// conformant runtime cannot reject the suggestion (which would drop the whole profile).
TEST(Bindings, EveryPathIsInTheSpecificationsComponentList) {
    for (const auto& profile : pv::xr::interaction_profiles()) {
        std::set<std::string> seen;
        for (const auto& b : profile.bindings) {
            const std::string hand = hand_of(b.path);
            ASSERT_FALSE(hand.empty()) << b.path;
            const std::string component(b.path.substr(std::string("/user/hand/").size() + hand.size()));
            const auto allowed = pv::xr::spec_components(profile.path, hand);
            EXPECT_NE(std::find(allowed.begin(), allowed.end(), component), allowed.end())
                << profile.path << " has no " << b.path;
            EXPECT_TRUE(seen.insert(std::string(b.path) + "#" + std::to_string(int(b.action))).second)
                << "duplicate " << b.path;
        }
    }
}

TEST(Bindings, PosesTriggerMenuAndHapticsOnBothHandsOfEveryProfile) {
    for (const auto& profile : pv::xr::interaction_profiles()) {
        for (ActionId a : {ActionId::kGripPose, ActionId::kAimPose, ActionId::kTrigger, ActionId::kMenuClick,
                           ActionId::kHaptic}) {
            for (const char* hand : {"left", "right"}) {
                const bool bound =
                    std::any_of(profile.bindings.begin(), profile.bindings.end(),
                                [&](const auto& b) { return b.action == a && hand_of(b.path) == hand; });
                EXPECT_TRUE(bound) << profile.path << " " << hand << " lacks " << pv::xr::action_info(a).name;
            }
        }
    }
}

TEST(Bindings, ViveBindsEveryActionToItsOwnComponent) {
    const auto* vive = pv::xr::find_profile("/interaction_profiles/htc/vive_controller");
    ASSERT_NE(vive, nullptr);
    EXPECT_EQ(vive->bindings.size(), size_t(2 * pv::xr::kActionCount));
    std::set<std::string_view> paths;
    for (const auto& b : vive->bindings) paths.insert(b.path);
    EXPECT_EQ(paths.size(), vive->bindings.size());
    EXPECT_TRUE(paths.count("/user/hand/right/input/trackpad/click"));
    EXPECT_TRUE(paths.count("/user/hand/left/input/squeeze/click"));
}

TEST(Bindings, ActionKindsFitTheirComponents) {
    for (const auto& profile : pv::xr::interaction_profiles()) {
        for (const auto& b : profile.bindings) {
            const auto kind = pv::xr::action_info(b.action).kind;
            if (kind == pv::xr::ActionKind::kPose) {
                EXPECT_TRUE(b.path.ends_with("/pose")) << b.path;
            }
            if (kind == pv::xr::ActionKind::kVibration) {
                EXPECT_TRUE(b.path.ends_with("/output/haptic")) << b.path;
            }
            if (b.path.ends_with("/pose")) {
                EXPECT_EQ(kind, pv::xr::ActionKind::kPose) << b.path;
            }
            if (b.path.ends_with("/x") || b.path.ends_with("/y")) {
                EXPECT_EQ(kind, pv::xr::ActionKind::kFloat) << b.path;
            }
        }
    }
}

TEST(Bindings, SpecListsDifferByHandForTouch) {
    const auto left = pv::xr::spec_components("/interaction_profiles/oculus/touch_controller", "left");
    const auto right = pv::xr::spec_components("/interaction_profiles/oculus/touch_controller", "right");
    EXPECT_NE(std::find(left.begin(), left.end(), "/input/menu/click"), left.end());
    EXPECT_EQ(std::find(right.begin(), right.end(), "/input/menu/click"), right.end());
    EXPECT_TRUE(pv::xr::spec_components("/interaction_profiles/unknown", "left").empty());
}

}  // namespace
