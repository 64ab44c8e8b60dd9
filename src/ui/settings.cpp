#include "polyvox/ui/settings.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace pv::ui {

bool apply(const Action& action, PanelSettings& s) {
    if (const auto* a = std::get_if<action::SetRotationLock>(&action))
        s.rotation_lock = a->on;
    else if (const auto* h = std::get_if<action::SetDominantHand>(&action))
        s.dominant_hand = h->hand;
    else if (const auto* d = std::get_if<action::SetPanelDistance>(&action))
        s.distance = std::clamp(d->metres, kMinPanelDistance, kMaxPanelDistance);
    else if (const auto* k = std::get_if<action::SetPanelScale>(&action))
        s.scale = std::clamp(k->scale, kMinPanelScale, kMaxPanelScale);
    else
        return false;
    return true;
}

std::filesystem::path default_settings_path() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    if (xdg && *xdg) return std::filesystem::path(xdg) / "polyvox" / "settings.json";
    const char* home = std::getenv("HOME");
    if (home && *home) return std::filesystem::path(home) / ".config" / "polyvox" / "settings.json";
    return "polyvox-settings.json";
}

namespace {

using nlohmann::json;

// Reads one field into `out`, adding to `errors` (and leaving the default) when it is wrong.
template <typename T, typename Check>
void field(const json& j, const char* name, T& out, std::vector<std::string>& errors, Check ok,
           const char* want) {
    if (!j.contains(name)) return;
    try {
        T v = j.at(name).get<T>();
        if (!ok(v)) throw std::out_of_range("");
        out = v;
    } catch (const std::exception&) {
        errors.push_back(std::string("\"") + name + "\" must be " + want + ", not " + j.at(name).dump());
    }
}

}  // namespace

SettingsLoad load_settings(const std::filesystem::path& path) {
    SettingsLoad r;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return r;
    r.found = true;
    std::ifstream in(path);
    if (!in) {
        r.error = "cannot read " + path.string() + "; using the default settings";
        return r;
    }
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        r.error = path.string() + " is not valid JSON (" + e.what() + "); using the default settings";
        return r;
    }
    if (!j.is_object()) {
        r.error = path.string() + " must hold a JSON object; using the default settings";
        return r;
    }
    std::vector<std::string> errors;
    PanelSettings& s = r.settings;
    field(
        j, "rotation_lock", s.rotation_lock, errors, [](bool) { return true; }, "true or false");
    std::string hand = input::to_string(s.dominant_hand);
    field(
        j, "dominant_hand", hand, errors, [](const std::string& h) { return h == "left" || h == "right"; },
        "\"left\" or \"right\"");
    s.dominant_hand = hand == "left" ? input::Hand::kLeft : input::Hand::kRight;
    std::vector<float> dir{s.direction.x, s.direction.y, s.direction.z};
    field(
        j, "panel_direction", dir, errors,
        [](const std::vector<float>& d) {
            return d.size() == 3 && std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2]) &&
                   d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1e-6f;
        },
        "three numbers, not all zero");
    s.direction = glm::normalize(glm::vec3(dir[0], dir[1], dir[2]));
    field(
        j, "panel_distance", s.distance, errors,
        [](float d) { return d >= kMinPanelDistance && d <= kMaxPanelDistance; },
        "a number of metres in 0.25..1.5");
    field(
        j, "panel_scale", s.scale, errors, [](float k) { return k >= kMinPanelScale && k <= kMaxPanelScale; },
        "a number in 0.5..2");
    if (!errors.empty()) {
        r.error = path.string() + ":";
        for (const std::string& e : errors) r.error += " " + e + ";";
        r.error += " using the defaults for those";
    }
    return r;
}

std::string save_settings(const std::filesystem::path& path, const PanelSettings& s) {
    json j = {
        {"rotation_lock", s.rotation_lock},
        {"dominant_hand", input::to_string(s.dominant_hand)},
        {"panel_direction", {s.direction.x, s.direction.y, s.direction.z}},
        {"panel_distance", s.distance},
        {"panel_scale", s.scale},
    };
    std::error_code ec;
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) return "cannot create " + path.parent_path().string() + ": " + ec.message();
    }
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << j.dump(2) << "\n";
        if (!out) return "cannot write " + tmp.string();
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) return "cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message();
    return {};
}

}  // namespace pv::ui
