#include "polyvox/input/input_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "polyvox/core/files.h"
#include "polyvox/core/json_input.h"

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

// Saturating, so that no time (a caller's t beyond the end, a NaN) is an overflowing conversion.
int64_t seconds_to_ns(double t) {
    constexpr double kMaxSeconds = 9e9;  // 285 years: within int64 nanoseconds
    if (!(t > -kMaxSeconds)) return t != t ? 0 : static_cast<int64_t>(-kMaxSeconds * 1e9);
    return static_cast<int64_t>(std::min(t, kMaxSeconds) * 1e9);
}

// The ranges docs/xr.md states: a pose within 10 km of the origin; an OpenXR quaternion
// [x, y, z, w] within kMaxQuaternionError of unit length (then normalised).
constexpr NumberRange kPosition{-1e4, 1e4};
constexpr NumberRange kQuaternionComponent{-1e6, 1e6};
constexpr float kMaxQuaternionError = 0.1f;

// A timeline's keys: every field known, every value checked, errors with the JSON pointer.
struct TimelineReader {
    JsonChecker check;

    void pose(const json& j, Pose& p, const std::string& at) const {
        check.object(j, at, {"p", "q"});
        if (const json* v = check.find(j, "p")) p.position = check.vec<3>(*v, at + "/p", kPosition);
        if (const json* v = check.find(j, "q")) {
            const glm::vec4 x = check.vec<4>(*v, at + "/q", kQuaternionComponent);
            const glm::quat q(x[3], x[0], x[1], x[2]);
            const float length = glm::length(q);
            if (!(std::abs(length - 1.0f) <= kMaxQuaternionError))
                check.fail(at + "/q", "is not a unit quaternion (length " + format_number(length) +
                                          "); [x, y, z, w] must have a length from 0.9 to 1.1");
            p.orientation = glm::normalize(q);
        }
    }

    void hand(const json& j, HandInput& h, const std::string& at) const {
        check.object(j, at,
                     {"grip", "aim", "valid", "grip_valid", "aim_valid", "trigger", "trackpad",
                      "trackpad_click", "trackpad_touch", "grip_click", "menu_click", "active"});
        if (const json* v = check.find(j, "grip")) pose(*v, h.grip, at + "/grip");
        if (const json* v = check.find(j, "aim"))
            pose(*v, h.aim, at + "/aim");
        else if (check.find(j, "grip"))
            h.aim = h.grip;
        if (const json* v = check.find(j, "valid"))
            h.grip_valid = h.aim_valid = check.boolean(*v, at + "/valid");
        if (const json* v = check.find(j, "grip_valid")) h.grip_valid = check.boolean(*v, at + "/grip_valid");
        if (const json* v = check.find(j, "aim_valid")) h.aim_valid = check.boolean(*v, at + "/aim_valid");
        if (const json* v = check.find(j, "trigger"))
            h.trigger = static_cast<float>(check.number(*v, at + "/trigger", {0.0, 1.0}));
        if (const json* v = check.find(j, "trackpad"))
            h.trackpad = check.vec<2>(*v, at + "/trackpad", {-1.0, 1.0});
        if (const json* v = check.find(j, "trackpad_click"))
            h.trackpad_click = check.boolean(*v, at + "/trackpad_click");
        if (const json* v = check.find(j, "trackpad_touch"))
            h.trackpad_touch = check.boolean(*v, at + "/trackpad_touch");
        if (const json* v = check.find(j, "grip_click")) h.grip_click = check.boolean(*v, at + "/grip_click");
        if (const json* v = check.find(j, "menu_click")) h.menu_click = check.boolean(*v, at + "/menu_click");
        if (const json* v = check.find(j, "active")) h.active = check.boolean(*v, at + "/active");
    }
};

}  // namespace

InputTimeline InputTimeline::parse(const std::string& text, const std::string& origin) {
    const json j = parse_json(text, origin);  // JsonInputError is a std::invalid_argument
    const TimelineReader r{JsonChecker(origin)};
    const JsonChecker& check = r.check;
    InputTimeline out;
    if (!j.is_object() || !j.contains("keys"))
        check.fail("", "needs a non-empty \"keys\" array (an input timeline, docs/xr.md)");
    check.object(j, "", {"comment", "about", "interpolation", "keys"});
    for (const char* text_field : {"comment", "about"})
        if (const json* v = check.find(j, text_field))
            check.string(*v, pointer_to("", text_field), kMaxTimelineBytes, false);
    if (const json* v = check.find(j, "interpolation")) {
        const std::string interpolation = check.string(*v, "/interpolation", 16);
        if (interpolation != "linear" && interpolation != "step")
            check.fail("/interpolation", "must be \"linear\" or \"step\", not \"" + interpolation + "\"");
        out.step_ = interpolation == "step";
    }
    const json& keys = j.at("keys");
    if (keys.is_array() && keys.empty())
        check.fail("/keys", "needs a non-empty \"keys\" array (at least one key)");
    check.array(keys, "/keys", 1, kMaxTimelineKeys);
    out.keys_.reserve(keys.size());
    InputFrame state = initial_state();
    for (size_t i = 0; i < keys.size(); ++i) {
        const std::string at = pointer_to("/keys", i);
        const json& key = keys[i];
        check.object(key, at, {"t", "head", "head_valid", "left", "right"});
        const double t = check.number(check.required(key, at, "t"), at + "/t", {0.0, kMaxTimelineSeconds});
        if (!out.keys_.empty() && !(t > out.keys_.back().t))
            check.fail(at + "/t", "must be greater than the key before's (" +
                                      format_number(out.keys_.back().t) + "), not " + format_number(t));
        if (const json* v = check.find(key, "head")) r.pose(*v, state.head, at + "/head");
        if (const json* v = check.find(key, "head_valid"))
            state.head_valid = check.boolean(*v, at + "/head_valid");
        if (const json* v = check.find(key, "left")) r.hand(*v, state.hands[0], at + "/left");
        if (const json* v = check.find(key, "right")) r.hand(*v, state.hands[1], at + "/right");
        state.time_ns = seconds_to_ns(t);
        out.keys_.push_back({t, state});
    }
    return out;
}

InputTimeline InputTimeline::load(const std::string& path) {
    std::string text;
    try {
        text = read_input_file(path, "the input timeline", kMaxTimelineBytes);
    } catch (const std::runtime_error& e) {  // not a regular file, too large, unreadable
        throw std::invalid_argument(e.what());
    }
    return parse(text, path);
}

InputFrame InputTimeline::sample(double t) const {
    if (keys_.empty()) return initial_state();
    auto after = std::upper_bound(keys_.begin(), keys_.end(), t,
                                  [](double v, const TimelineKey& k) { return v < k.t; });
    if (after == keys_.begin()) return keys_.front().state;
    const TimelineKey& a = *(after - 1);
    InputFrame out = a.state;
    out.time_ns = seconds_to_ns(t);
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
