// settings.h — the UI's persisted settings (the panel's placement, the dominant hand) and their
// JSON file, $XDG_CONFIG_HOME/polyvox/settings.json by default.
#pragma once

#include <filesystem>
#include <string>

#include <glm/glm.hpp>

#include "polyvox/input/input_frame.h"
#include "polyvox/ui/action.h"

namespace pv::ui {

inline constexpr float kMinPanelDistance = 0.25f, kMaxPanelDistance = 1.50f;  // metres
inline constexpr float kMinPanelScale = 0.5f, kMaxPanelScale = 2.0f;

struct PanelSettings {
    bool rotation_lock = false;  // false: position lock (the default, design 4.4)
    input::Hand dominant_hand = input::Hand::kRight;
    // Where the panel's centre sits relative to the head: a unit direction in the reference frame
    // (position lock: the yaw-only frame taken when the panel was placed; rotation lock: the head's
    // own frame), x right, y up, -z forward; times `distance` metres.
    glm::vec3 direction = glm::normalize(glm::vec3(-0.35f, -0.25f, -1.0f));
    float distance = 0.6f;
    float scale = 1.0f;  // 1: the panel is kPanelWidth metres wide (placement.h)

    friend bool operator==(const PanelSettings&, const PanelSettings&) = default;
};

// Applies the Actions that are the UI's own business (rotation lock, dominant hand, panel distance
// and scale) to `settings`, clamped to their ranges; returns false for every other Action, which
// the Interchange handles.
bool apply(const Action& action, PanelSettings& settings);

// $XDG_CONFIG_HOME/polyvox/settings.json, or ~/.config/polyvox/settings.json when XDG_CONFIG_HOME is
// unset or empty, or ./polyvox-settings.json when HOME is unset too.
std::filesystem::path default_settings_path();

struct SettingsLoad {
    PanelSettings settings;  // the file's values; defaults for anything missing or unreadable
    bool found = false;      // the file exists
    std::string error;       // empty when the file was read cleanly (or does not exist)
};

// Never throws: a corrupt file, a wrong type or an out-of-range value gives an error naming the
// file and what was wrong, and the defaults for what could not be read.
SettingsLoad load_settings(const std::filesystem::path& path);

// Writes the file (creating its folder), through a temporary file and a rename so a crash never
// leaves half a file. Returns an error message, empty on success.
std::string save_settings(const std::filesystem::path& path, const PanelSettings& settings);

}  // namespace pv::ui
