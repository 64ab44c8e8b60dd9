// The settings file: round trip, missing, corrupt and wrong-typed files, and where it lives.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "polyvox/ui/settings.h"

namespace pv::ui {
namespace {

class UiSettings : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("polyvox-ui-settings-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path file() const { return dir_ / "polyvox" / "settings.json"; }

    std::filesystem::path dir_;
};

TEST_F(UiSettings, RoundTrip) {
    PanelSettings s;
    s.rotation_lock = true;
    s.dominant_hand = input::Hand::kLeft;
    s.direction = glm::normalize(glm::vec3(0.5f, 0.1f, -1.0f));
    s.distance = 0.9f;
    s.scale = 1.4f;
    ASSERT_EQ(save_settings(file(), s), "");  // creates the folder
    const SettingsLoad r = load_settings(file());
    EXPECT_TRUE(r.found);
    EXPECT_EQ(r.error, "");
    EXPECT_EQ(r.settings.rotation_lock, true);
    EXPECT_EQ(r.settings.dominant_hand, input::Hand::kLeft);
    EXPECT_NEAR(r.settings.direction.x, s.direction.x, 1e-6f);
    EXPECT_NEAR(r.settings.direction.z, s.direction.z, 1e-6f);
    EXPECT_FLOAT_EQ(r.settings.distance, 0.9f);
    EXPECT_FLOAT_EQ(r.settings.scale, 1.4f);
    EXPECT_FALSE(std::filesystem::exists(file().string() + ".tmp"));
}

TEST_F(UiSettings, MissingFileIsDefaultsWithoutError) {
    const SettingsLoad r = load_settings(file());
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.error, "");
    EXPECT_EQ(r.settings, PanelSettings{});
}

TEST_F(UiSettings, CorruptFileKeepsDefaultsAndSaysWhy) {
    std::filesystem::create_directories(file().parent_path());
    std::ofstream(file()) << "{ \"rotation_lock\": tru";
    const SettingsLoad r = load_settings(file());
    EXPECT_TRUE(r.found);
    EXPECT_NE(r.error.find(file().string()), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("not valid JSON"), std::string::npos) << r.error;
    EXPECT_EQ(r.settings, PanelSettings{});
}

TEST_F(UiSettings, WrongFieldsKeepTheirDefaultsAndTheRestIsRead) {
    std::filesystem::create_directories(file().parent_path());
    std::ofstream(file()) << R"({"rotation_lock": true, "panel_distance": "far", "panel_scale": 9,
                                 "dominant_hand": "middle", "panel_direction": [0, 0, 0]})";
    const SettingsLoad r = load_settings(file());
    EXPECT_TRUE(r.settings.rotation_lock);
    EXPECT_EQ(r.settings.distance, PanelSettings{}.distance);
    EXPECT_EQ(r.settings.scale, PanelSettings{}.scale);
    EXPECT_EQ(r.settings.dominant_hand, PanelSettings{}.dominant_hand);
    EXPECT_EQ(r.settings.direction, PanelSettings{}.direction);
    for (const char* name : {"panel_distance", "panel_scale", "dominant_hand", "panel_direction"})
        EXPECT_NE(r.error.find(name), std::string::npos) << name << " in: " << r.error;
}

TEST_F(UiSettings, NotAnObjectIsAnError) {
    std::filesystem::create_directories(file().parent_path());
    std::ofstream(file()) << "[1, 2]";
    const SettingsLoad r = load_settings(file());
    EXPECT_NE(r.error.find("JSON object"), std::string::npos) << r.error;
}

TEST_F(UiSettings, DefaultPathFollowsXdgConfigHome) {
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(default_settings_path(), std::filesystem::path("/tmp/xdg-test/polyvox/settings.json"));
    ::setenv("XDG_CONFIG_HOME", "", 1);
    const char* home = std::getenv("HOME");
    if (home && *home) {
        EXPECT_EQ(default_settings_path(), std::filesystem::path(home) / ".config/polyvox/settings.json");
    }
    if (old)
        ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    else
        ::unsetenv("XDG_CONFIG_HOME");
}

TEST_F(UiSettings, ApplyClampsAndLeavesOtherActionsAlone) {
    PanelSettings s;
    EXPECT_TRUE(apply(action::SetPanelDistance{9.0f}, s));
    EXPECT_FLOAT_EQ(s.distance, kMaxPanelDistance);
    EXPECT_TRUE(apply(action::SetPanelScale{0.1f}, s));
    EXPECT_FLOAT_EQ(s.scale, kMinPanelScale);
    EXPECT_TRUE(apply(action::SetRotationLock{true}, s));
    EXPECT_TRUE(s.rotation_lock);
    EXPECT_TRUE(apply(action::SetDominantHand{input::Hand::kLeft}, s));
    EXPECT_EQ(s.dominant_hand, input::Hand::kLeft);
    const PanelSettings before = s;
    EXPECT_FALSE(apply(action::Undo{}, s));
    EXPECT_FALSE(apply(action::NewLayer{0.01f, 8}, s));
    EXPECT_EQ(s, before);
}

TEST_F(UiSettings, UnwritablePathIsAnError) {
    // A file where the folder should be.
    const std::filesystem::path blocked = dir_ / "polyvox" / "settings.json" / "inner.json";
    std::filesystem::create_directories(file().parent_path());
    std::ofstream(file()) << "{}";
    EXPECT_NE(save_settings(blocked, PanelSettings{}), "");
}

}  // namespace
}  // namespace pv::ui
