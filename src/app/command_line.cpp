// command_line.cpp — the options of `polyvox` (the session modes) and of its `render` and
// `replay` commands. They live together so that CLI11, which is heavy to compile, is compiled in
// few files: the commands' own files see it only as a declared class (session_modes.h).
#include <CLI/CLI.hpp>

#include <string>

#include "polyvox/render/resolution_scale.h"
#include "render_command.h"
#include "session_modes.h"

namespace pv::app {
namespace {

// An output's name given as "" is a mistake, not "no output": said at once, naming the option.
const CLI::Validator kFileName(
    [](std::string& name) { return name.empty() ? std::string("the file name is empty") : std::string(); },
    "FILE");

}  // namespace

void add_session_options(CLI::App& app, SessionOptions& o) {
    app.add_option("--frames", o.frames, "Run this many frames, then end the session cleanly")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--input-log", o.input_log,
                   "Write each frame's input (JSON, one line a frame) to this file")
        ->check(kFileName);
    auto* desktop = app.add_flag_callback(
        "--desktop", [&o] { o.mode = SessionMode::kDesktop; },
        "Paint in a desktop window with the mouse (docs/desktop.md), even when OpenXR is available");
    auto* simulate =
        app.add_flag_callback(
               "--simulate-xr", [&o] { o.mode = SessionMode::kSimulateXr; },
               "Simulate the headset and controllers with mouse and keyboard in a window, for trying "
               "the XR controls (docs/xr.md)")
            ->excludes(desktop);
    app.add_flag_callback(
           "--xr", [&o] { o.mode = SessionMode::kXr; },
           "Use OpenXR and fail when no runtime is active (default: fall back to the desktop)")
        ->excludes(desktop)
        ->excludes(simulate);
    app.add_option("--eye-shots", o.eye_shots,
                   "Write the last frame's eye images to PREFIX-left.png and PREFIX-right.png")
        ->check(kFileName);
    app.add_option("--scene", o.scene, "Start from a stroke script (.json) or a scene file (.pvox)");
    app.add_option("--voxels", o.voxels, "On exit, write every filled voxel as CSV (layer,i,j,k,r,g,b,a)")
        ->check(kFileName);
    app.add_flag("--recover", o.recover, "Start from the autosaved painting (~/PolyVox/recovery.pvox)");
    app.add_option("--eye-width", o.eye_width, "XR: cap each eye's swapchain width in pixels")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--documents", o.documents,
                   "Folder for the painting, its exports and the recovery file (default: ~/PolyVox)");
    app.add_option("--autosave", o.autosave_s,
                   "Seconds between autosaves of the recovery file (0: never; a signal still saves)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--render-scale", o.render_scale,
                   "The cone trace's resolution per axis: auto (lower it when frames miss the display's "
                   "rate, docs/renderer.md) or a pinned scale from 0.35 to 1")
        ->capture_default_str()
        ->check([](const std::string& text) {
            try {
                render::parse_resolution_scale(text, 0.0);
                return std::string();
            } catch (const std::invalid_argument& e) {
                return std::string(e.what());
            }
        });
}

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "replay", "Replay a stroke script (docs/replay.md) or an input timeline (docs/xr.md) headless");
    cmd->add_option("script", o.timeline, "Stroke script or input timeline (JSON)")->required();
    // --frames, --fps, --size and --camera are checked by check_values (cli_numbers.h's ranges).
    cmd->add_option("--frames", o.frames, "Timeline: frames to run, 0 to 3600000 (default: its length)");
    cmd->add_option("--fps", o.fps, "Timeline: frames per second of timeline time, 0.01 to 1000")
        ->capture_default_str();
    cmd->add_option("--input-log", o.input_log,
                    "Timeline: write each frame's input (JSON lines) to this file")
        ->check(kFileName);
    cmd->add_option("--png", o.png, "Write a PNG of the painting (a timeline: seen from the scripted head)")
        ->check(kFileName);
    cmd->add_option("--camera", o.camera, "EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES] for --png (default: framed)");
    cmd->add_option("--voxels", o.voxels, "Write every filled voxel as CSV (layer,i,j,k,r,g,b,a)")
        ->check(kFileName);
    cmd->add_option("--out", o.out, "Save the painting as a scene file (.pvox)")->check(kFileName);
    cmd->add_option("--scene", o.scene,
                    "Timeline: the stroke script or .pvox to start from (default: an empty canvas)");
    cmd->add_option("--size", o.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--cl-device", o.cl_device, "OpenCL device (as for --info)");
    cmd->add_option("--documents", o.documents,
                    "Timeline: keep a recovery file (autosaved, and on exit) in this folder "
                    "(default: none; ~/PolyVox is never touched)")
        ->check(kFileName);
    cmd->add_option("--autosave", o.autosave_s,
                    "Timeline: seconds of timeline time between autosaves of the recovery file (0: never)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    return cmd;
}

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless into a PNG (or in a window)");
    cmd->add_option("--scene", o.scene,
                    "builtin:NAME (voxel, sphere, room, pair, painted) or a stroke script (JSON)")
        ->capture_default_str();
    cmd->add_option("--camera", o.camera,
                    "EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES]: eye and target in metres (within 1e6), fov 0.1 to 179");
    cmd->add_option("--size", o.size, "Image size per eye, WxH (each 1 to 16384, at most 2^25 pixels in all)")
        ->capture_default_str();
    cmd->add_option("--out", o.out, "PNG file to write")->capture_default_str();
    cmd->add_option(
        "--brush", o.brush,
        "X,Y,Z,DIAMETER[,R,G,B]: draw a brush-tip preview there (diameter up to 10 m, colour 0..1)");
    cmd->add_option("--select", o.selected, "Outline the box of this SVO (index in the scene; -1: none)");
    cmd->add_flag("--stereo", o.stereo, "Both eyes side by side (the image is 2W x H)");
    cmd->add_flag("--no-grid", o.no_grid, "Leave out the floor grid");
    cmd->add_flag("--visits", o.visits, "Show nodes visited per pixel (white = 64) instead of colour");
    cmd->add_flag("--window", o.window, "Show the scene in a window instead of writing a PNG");
    cmd->add_option("--cl-device", o.cl_device, "OpenCL device (as for --info)");
    return cmd;
}

}  // namespace pv::app
