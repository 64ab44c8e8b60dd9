// script_replay.h — `polyvox replay SCRIPT.json` for stroke scripts (docs/replay.md): the
// commands run headless through the Interchange's Engine; a summary on the console, and on
// request every filled voxel as CSV and a PNG of the painting.
#pragma once

#include <memory>
#include <string>

#include "builtin_scenes.h"
#include "polyvox/interchange/engine.h"

namespace pv::app {

struct ScriptReplayOptions {
    std::string script;
    std::string voxels;  // CSV path; empty: none
    std::string png;     // PNG path; empty: none
    std::string camera;  // EX,EY,EZ,TX,TY,TZ[,FOV]; empty: framed automatically
    std::string size = "960x540";
    std::string out;  // scene file (.pvox) to save the painting to
    std::string cl_device;
    bool quiet = false;
};

// A painting from a stroke script (.json, replayed) or a scene file (.pvox, opened) in a new
// Engine; the script's refusals go to stderr. Throws naming the file for anything unreadable.
std::unique_ptr<interchange::Engine> load_painting(cl::Runtime& runtime, const std::string& path);

// The engine's visible layers as a render scene, with a camera that frames the painting.
render::Scene painting_scene(interchange::Engine& engine);

// 0 when every command ran, 2 when some were refused (each reported), 1 when an output could not
// be written (each reported; the others are written) or on a fatal error (thrown; outputs that
// cannot be written, a bad --size or --camera are refused before the script runs).
int run_script_replay(const ScriptReplayOptions& options);

}  // namespace pv::app
