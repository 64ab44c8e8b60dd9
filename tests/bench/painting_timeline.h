// painting_timeline.h — the painting-session benchmark's input: 60 s of an artist at 90 Hz
// (5,400 frames), written by code as an input timeline (docs/xr.md), so the same bytes come out
// every run and no multi-megabyte file lives in the tree. bench_painting_session replays it;
// `polyvox replay FILE --fps 90` plays the copy it writes into the build folder.
//
// What happens (seconds are approximate; events carry exact frames): detail strokes with the
// default 2 cm tip (r = 2 voxels of the 5 mm canvas), then the menu (left trackpad) grows the
// tip to r = 4, 8.6, 18 and 31 voxels with strokes at each size, a paint stroke over earlier
// ones, an Undo of the largest stroke, a remove stroke, a new layer (depth 8) with small
// strokes in it, and a switch back to the canvas layer for the last strokes.
#pragma once

#include <string>
#include <vector>

namespace pv::bench {

inline constexpr double kTimelineFps = 90.0;
inline constexpr double kTimelineSeconds = 60.0;

// A frame on which the timeline makes the menu do something, or a tool runs for the first time.
struct TimelineEvent {
    enum Kind { kUndo, kNewLayer, kSelectLayer, kSetTool, kFirstUseOfTool };
    Kind kind;
    int frame;         // the frame whose input fires it (frame f is sampled at f / kTimelineFps)
    std::string what;  // e.g. the tool's name
};

struct PaintingTimeline {
    std::string json;  // the timeline file's text ("interpolation": "step", a key per changed frame)
    std::vector<TimelineEvent> events;
    int frames = 0;   // frames to replay: kTimelineSeconds * kTimelineFps
    int strokes = 0;  // trigger presses of the painting (right) hand
};

PaintingTimeline painting_timeline();

const char* to_string(TimelineEvent::Kind kind);

}  // namespace pv::bench
