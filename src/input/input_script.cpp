#include "polyvox/input/input_script.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace pv::input {
namespace {

using nlohmann::json;

json pose_json(const Pose& p) {
    return {{"p", {p.position.x, p.position.y, p.position.z}},
            {"q", {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}}};
}

void read_pose(const json& j, Pose& p, const std::string& where) {
    if (!j.is_object()) throw std::invalid_argument(where + " must be an object with \"p\" and \"q\"");
    if (j.contains("p")) {
        const auto& v = j.at("p");
        if (!v.is_array() || v.size() != 3) throw std::invalid_argument(where + ".p must be [x, y, z]");
        p.position = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
    }
    if (j.contains("q")) {
        const auto& v = j.at("q");
        if (!v.is_array() || v.size() != 4) throw std::invalid_argument(where + ".q must be [x, y, z, w]");
        const glm::quat q(v[3].get<float>(), v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
        if (glm::length(q) < 1e-6f) throw std::invalid_argument(where + ".q is not a rotation (zero length)");
        p.orientation = glm::normalize(q);
    }
}

json hand_json(const HandInput& h) {
    return {{"grip_valid", h.grip_valid},
            {"aim_valid", h.aim_valid},
            {"grip", pose_json(h.grip)},
            {"aim", pose_json(h.aim)},
            {"trigger", h.trigger},
            {"trackpad", {h.trackpad.x, h.trackpad.y}},
            {"trackpad_click", h.trackpad_click},
            {"trackpad_touch", h.trackpad_touch},
            {"grip_click", h.grip_click},
            {"menu_click", h.menu_click},
            {"active", h.active}};
}

template <typename T>
void maybe(const json& j, const char* key, T& out) {
    if (j.contains(key)) out = j.at(key).get<T>();
}

void read_hand(const json& j, HandInput& h, const std::string& where) {
    if (!j.is_object()) throw std::invalid_argument(where + " must be an object");
    bool aim_given = false;
    if (j.contains("grip")) read_pose(j.at("grip"), h.grip, where + ".grip");
    if (j.contains("aim")) {
        read_pose(j.at("aim"), h.aim, where + ".aim");
        aim_given = true;
    }
    if (!aim_given && j.contains("grip")) h.aim = h.grip;
    if (j.contains("valid")) h.grip_valid = h.aim_valid = j.at("valid").get<bool>();
    maybe(j, "grip_valid", h.grip_valid);
    maybe(j, "aim_valid", h.aim_valid);
    maybe(j, "trigger", h.trigger);
    if (j.contains("trackpad")) {
        const auto& v = j.at("trackpad");
        if (!v.is_array() || v.size() != 2) throw std::invalid_argument(where + ".trackpad must be [x, y]");
        h.trackpad = {v[0].get<float>(), v[1].get<float>()};
    }
    maybe(j, "trackpad_click", h.trackpad_click);
    maybe(j, "trackpad_touch", h.trackpad_touch);
    maybe(j, "grip_click", h.grip_click);
    maybe(j, "menu_click", h.menu_click);
    maybe(j, "active", h.active);
}

InputFrame initial_state() {
    InputFrame f;
    f.source = InputSource::kScripted;
    f.focused = true;
    f.head_valid = true;
    f.head.position = {0.0f, 1.6f, 0.0f};
    for (int h = 0; h < kHandCount; ++h) {
        HandInput& hand = f.hands[h];
        hand.grip_valid = hand.aim_valid = hand.active = true;
        hand.grip.position = {h == 0 ? -0.2f : 0.2f, 1.2f, -0.3f};
        hand.aim = hand.grip;
    }
    return f;
}

Pose mix(const Pose& a, const Pose& b, float s) {
    return {glm::mix(a.position, b.position, s), glm::slerp(a.orientation, b.orientation, s)};
}

}  // namespace

InputTimeline InputTimeline::parse(const std::string& text, const std::string& origin) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw std::invalid_argument(origin + ": not JSON: " + e.what());
    }
    InputTimeline out;
    try {
        if (!j.is_object() || !j.contains("keys") || !j.at("keys").is_array() || j.at("keys").empty())
            throw std::invalid_argument("needs a non-empty \"keys\" array");
        const std::string interpolation = j.value("interpolation", std::string("linear"));
        if (interpolation != "linear" && interpolation != "step")
            throw std::invalid_argument("\"interpolation\" must be \"linear\" or \"step\", not \"" +
                                        interpolation + "\"");
        out.step_ = interpolation == "step";
        InputFrame state = initial_state();
        double last_t = -1.0;
        int index = 0;
        for (const json& key : j.at("keys")) {
            const std::string where = "keys[" + std::to_string(index++) + "]";
            if (!key.is_object() || !key.contains("t"))
                throw std::invalid_argument(where + " needs \"t\" (seconds)");
            const double t = key.at("t").get<double>();
            if (!(t > last_t)) throw std::invalid_argument(where + ".t must be greater than the key before");
            last_t = t;
            if (key.contains("head")) read_pose(key.at("head"), state.head, where + ".head");
            maybe(key, "head_valid", state.head_valid);
            if (key.contains("left")) read_hand(key.at("left"), state.hands[0], where + ".left");
            if (key.contains("right")) read_hand(key.at("right"), state.hands[1], where + ".right");
            state.time_ns = static_cast<int64_t>(t * 1e9);
            out.keys_.push_back({t, state});
        }
    } catch (const json::exception& e) {
        throw std::invalid_argument(origin + ": " + e.what());
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(origin + ": " + e.what());
    }
    return out;
}

InputTimeline InputTimeline::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("cannot read input timeline " + path);
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), path);
}

InputFrame InputTimeline::sample(double t) const {
    if (keys_.empty()) return initial_state();
    auto after = std::upper_bound(keys_.begin(), keys_.end(), t,
                                  [](double v, const TimelineKey& k) { return v < k.t; });
    if (after == keys_.begin()) return keys_.front().state;
    const TimelineKey& a = *(after - 1);
    InputFrame out = a.state;
    out.time_ns = static_cast<int64_t>(t * 1e9);
    if (step_ || after == keys_.end()) return out;
    const TimelineKey& b = *after;
    const float s = static_cast<float>((t - a.t) / (b.t - a.t));
    out.head = mix(a.state.head, b.state.head, s);
    for (int h = 0; h < kHandCount; ++h) {
        HandInput& o = out.hands[h];
        const HandInput &ha = a.state.hands[h], &hb = b.state.hands[h];
        o.grip = mix(ha.grip, hb.grip, s);
        o.aim = mix(ha.aim, hb.aim, s);
        o.trigger = glm::mix(ha.trigger, hb.trigger, s);
        o.trackpad = glm::mix(ha.trackpad, hb.trackpad, s);
    }
    return out;
}

std::string input_log_line(const InputFrame& f, const std::string& session_state,
                           const std::string& left_event, const std::string& right_event) {
    json j = {{"frame", f.frame},
              {"t_ns", f.time_ns},
              {"source", to_string(f.source)},
              {"state", session_state},
              {"focused", f.focused},
              {"head_valid", f.head_valid},
              {"head", pose_json(f.head)},
              {"left", hand_json(f.hands[0])},
              {"right", hand_json(f.hands[1])}};
    if (!left_event.empty()) j["left"]["stroke"] = left_event;
    if (!right_event.empty()) j["right"]["stroke"] = right_event;
    return j.dump();
}

InputLogEntry parse_input_log_line(const std::string& line) {
    InputLogEntry e;
    try {
        const json j = json::parse(line);
        e.frame.frame = j.at("frame").get<uint64_t>();
        e.frame.time_ns = j.at("t_ns").get<int64_t>();
        e.frame.focused = j.at("focused").get<bool>();
        e.frame.head_valid = j.at("head_valid").get<bool>();
        e.state = j.at("state").get<std::string>();
        const std::string source = j.at("source").get<std::string>();
        e.frame.source = source == "openxr"     ? InputSource::kOpenXr
                         : source == "desktop"  ? InputSource::kDesktop
                         : source == "scripted" ? InputSource::kScripted
                                                : InputSource::kNone;
        read_pose(j.at("head"), e.frame.head, "head");
        read_hand(j.at("left"), e.frame.hands[0], "left");
        read_hand(j.at("right"), e.frame.hands[1], "right");
    } catch (const json::exception& ex) {
        throw std::invalid_argument(std::string("input log line: ") + ex.what());
    }
    return e;
}

std::vector<InputLogEntry> load_input_log(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("cannot read input log " + path);
    std::vector<InputLogEntry> out;
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) out.push_back(parse_input_log_line(line));
    return out;
}

}  // namespace pv::input
