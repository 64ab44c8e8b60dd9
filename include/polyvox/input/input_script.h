// input_script.h — InputFrames as text: the input log (`polyvox --input-log`, one JSON object a
// line) and input timelines (scripted input for tests, `polyvox replay` and the remote-driver
// client). Both use the same field names; docs/xr.md describes them.
//
// Timeline file:
//   {"interpolation": "step" | "linear",          // default "linear"
//    "keys": [{"t": 0.0,                           // seconds
//              "head": {"p": [x, y, z], "q": [x, y, z, w]},
//              "left":  {"grip": {...}, "aim": {...}, "valid": true, "trigger": 0.0,
//                        "trackpad": [x, y], "trackpad_click": false, "trackpad_touch": false,
//                        "grip_click": false, "menu_click": false},
//              "right": {...}}, ...]}
// A key leaves out what does not change: missing fields keep the previous key's values (the
// first key starts from a head at 1.6 m and hands 0.2 m either side, tracked, nothing pressed).
// "aim" defaults to "grip". Quaternions are in OpenXR order (x, y, z, w). An optional "comment"
// (or "about") string is free text. Every other field is an error, and every value is checked:
// times 0..kMaxTimelineSeconds and increasing, positions within ±10 km, quaternions within 0.1 of
// unit length, trigger 0..1, trackpad -1..1; errors name the file and the JSON pointer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "polyvox/input/input_frame.h"

namespace pv::input {

// What a timeline may hold (docs/xr.md).
inline constexpr uint64_t kMaxTimelineBytes = 16u << 20;
inline constexpr size_t kMaxTimelineKeys = 100'000;
inline constexpr double kMaxTimelineSeconds = 3600.0;  // an hour

struct TimelineKey {
    double t = 0.0;
    InputFrame state;
};

class InputTimeline {
public:
    // Throws std::invalid_argument naming the file and where (a JSON pointer, or the line and
    // column of a syntax error) it is wrong; a file that is not regular or larger than
    // kMaxTimelineBytes is refused unread.
    static InputTimeline load(const std::string& path);
    static InputTimeline parse(const std::string& json_text, const std::string& origin = "timeline");

    const std::vector<TimelineKey>& keys() const { return keys_; }
    bool step() const { return step_; }
    double duration() const { return keys_.empty() ? 0.0 : keys_.back().t; }
    // The state at `t` seconds (clamped to the ends): the last key at or before t when stepping, else
    // poses slerped and values blended linearly between keys, booleans from the earlier key.
    InputFrame sample(double t) const;

private:
    std::vector<TimelineKey> keys_;
    bool step_ = false;
};

// One line of the input log (no newline): the frame, its session state and stroke events.
std::string input_log_line(const InputFrame& frame, const std::string& session_state,
                           const std::string& left_event = "", const std::string& right_event = "");

struct InputLogEntry {
    InputFrame frame;
    std::string state;  // session state name, or "desktop" / "scripted"
};
// Throws std::invalid_argument on a line that is not a log entry.
InputLogEntry parse_input_log_line(const std::string& line);
std::vector<InputLogEntry> load_input_log(const std::string& path);

}  // namespace pv::input
