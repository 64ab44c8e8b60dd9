// replay.h — stroke scripts (docs/replay.md): a JSON list of commands — layers, brushes, strokes
// as polylines in world metres, mirrors — run headless through the same Engine the headset uses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "polyvox/interchange/engine.h"

namespace pv::interchange {

// A script that cannot be read: names the file and where in it (a JSON pointer) it went wrong.
class ReplayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What a script may hold (docs/replay.md): bounds on the file and its counts, so that no script
// takes unbounded memory or time to read.
inline constexpr uint64_t kMaxScriptBytes = 16u << 20;
inline constexpr size_t kMaxScriptCommands = 100'000;
inline constexpr size_t kMaxStrokePoints = 100'000;
inline constexpr size_t kMaxScriptSegments = size_t{1} << 20;  // all strokes' segments together
inline constexpr size_t kMaxStepPieces = size_t{1} << 16;      // pieces of one step between two points

struct ReplayScript {
    std::string name;               // the file, for messages
    EngineDesc engine;              // from the optional "memory" object
    std::vector<Command> commands;  // strokes already split into segments
    // For each command, the index of the script's command it came from ("/commands/N"): the
    // runner reports a stroke's segments together. Empty: each command is its own.
    std::vector<uint32_t> sources;
    uint32_t strokes = 0;
};

// Throws ReplayError naming the file and the JSON pointer (or line and column) of what is wrong:
// a file that is not regular or larger than kMaxScriptBytes, not JSON, an unknown field, a wrong
// type, a number out of its documented range, more than the counts above.
ReplayScript load_replay(const std::string& path);
ReplayScript parse_replay(const nlohmann::json& script, const std::string& name);

// What `polyvox replay FILE` holds, decided by its content: a "polyvox_replay" field makes it a
// stroke script, a "keys" field an input timeline (docs/xr.md). Throws ReplayError for a file that
// cannot be read as JSON, or that is neither (saying what it lacks).
enum class ReplayFileKind { kStrokeScript, kInputTimeline };
ReplayFileKind replay_file_kind(const std::string& path);

// A polyline as the segments of one stroke: a dab at the first point (BEGIN), then each step
// (MIDDLE, split to at most half the tip's smallest extent), the last one END. Throws
// std::invalid_argument for a step of more than kMaxStepPieces pieces or more than `max_segments`
// segments in all (before making them).
std::vector<PaintSegment> stroke_segments(const std::vector<glm::vec3>& points, const PaintSegment& prototype,
                                          size_t max_segments = kMaxScriptSegments);

struct ReplaySummary {
    uint32_t strokes = 0;
    uint64_t commands = 0;
    uint64_t segments = 0;
    uint64_t failed = 0;  // commands refused or failed (each reported on `log`)
    uint64_t used_nodes = 0;
    double seconds = 0.0;
    double ms_per_segment() const { return segments ? seconds * 1e3 / double(segments) : 0.0; }
};

// Runs every command; failures and warnings go to `log` and the run goes on, as a session would.
// They are reported per script command, once its segments have run: a refused stroke is one line,
// "error: FILE: /commands/N (stroke): 28 of 28 segments refused, the first: WHY", and a warning
// repeated by its segments is one line with a count. Progress every ~10 % when `progress` is set.
ReplaySummary replay(Engine& engine, const ReplayScript& script, std::ostream& log, bool progress);

// The most voxels write_voxels_csv writes (about 400 MB of text); a larger painting is refused.
inline constexpr uint64_t kMaxCsvVoxels = uint64_t{16} << 20;

// Every filled leaf voxel of every layer: "layer,i,j,k,r,g,b,a" after a header line of the same
// names, layers in order, voxels sorted by (i, j, k); r, g, b, a are 0..255.
void write_voxels_csv(Engine& engine, std::ostream& out);

}  // namespace pv::interchange
