// replay.h — stroke scripts (docs/replay.md): a JSON list of commands — layers, brushes, strokes
// as polylines in world metres, mirrors — run headless through the same Engine the headset uses.
#pragma once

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

struct ReplayScript {
    std::string name;               // the file, for messages
    EngineDesc engine;              // from the optional "memory" object
    std::vector<Command> commands;  // strokes already split into segments
    uint32_t strokes = 0;
};

ReplayScript load_replay(const std::string& path);
ReplayScript parse_replay(const nlohmann::json& script, const std::string& name);

// A polyline as the segments of one stroke: a dab at the first point (BEGIN), then each step
// (MIDDLE, split to at most half the tip's smallest extent), the last one END.
std::vector<PaintSegment> stroke_segments(const std::vector<glm::vec3>& points,
                                          const PaintSegment& prototype);

struct ReplaySummary {
    uint32_t strokes = 0;
    uint64_t commands = 0;
    uint64_t segments = 0;
    uint64_t failed = 0;  // commands refused or failed (each reported on `log`)
    uint64_t used_nodes = 0;
    double seconds = 0.0;
    double ms_per_segment() const { return segments ? seconds * 1e3 / double(segments) : 0.0; }
};

// Runs every command; failures and warnings go to `log` (with the command) and the run goes on,
// as a session would. Progress every ~10 % when `progress` is set.
ReplaySummary replay(Engine& engine, const ReplayScript& script, std::ostream& log, bool progress);

// Every filled leaf voxel of every layer: "layer,i,j,k,r,g,b,a" after a header line of the same
// names, layers in order, voxels sorted by (i, j, k); r, g, b, a are 0..255.
void write_voxels_csv(Engine& engine, std::ostream& out);

}  // namespace pv::interchange
