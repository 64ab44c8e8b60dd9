// polyvox — the application's entry point: the session (OpenXR, else the desktop simulator),
// `--info` (the device report), `render`, `replay`, `export`; the headless demo when neither a
// headset nor a display is there.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_numbers.h"
#include "device_report.h"
#include "polyvox/core/data_root.h"
#include "polyvox/xr/runtime_probe.h"
#include "render_command.h"
#include "scene_commands.h"
#include "script_replay.h"
#include "session_modes.h"

int main(int argc, char** argv) {
    CLI::App app{"PolyVox: paint solid, coloured 3D geometry into sparse voxel octrees"};
    pv::app::InfoOptions info;
    bool show_info = false;
    app.add_flag("--info", show_info,
                 "Print the OpenCL devices, the chosen one, the heap-set count and the OpenXR runtime");
    app.add_option(
        "--cl-device", info.cl_device,
        "Use the OpenCL device whose platform or device name contains this text (also POLYVOX_CL_DEVICE)");
    app.add_option("--heap-sets", info.heap_sets, "Number of heap sets (default: derived from the device)")
        ->check(pv::app::positive_number_problem, "N > 0");
    pv::app::RenderOptions render;
    CLI::App* render_cmd = pv::app::add_render_command(app, render);
    pv::app::SessionOptions session;
    pv::app::add_session_options(app, session);
    bool probe_xr = false;
    app.add_flag("--probe-xr", probe_xr, "Say whether an OpenXR runtime is active; exit 0 if so, 3 if not");
    pv::app::ReplayOptions replay;
    CLI::App* replay_cmd = pv::app::add_replay_command(app, replay);
    pv::app::SceneCommandOptions scene_options;
    const pv::app::SceneCommands scene_cmds = pv::app::add_scene_commands(app, scene_options);
    CLI11_PARSE(app, argc, argv);
    session.cl_device = info.cl_device;
    static pv::app::InfoOptions fallback_info;
    fallback_info = info;

    try {
        if (auto rc = pv::app::run_scene_commands(scene_cmds, scene_options)) return *rc;
        if (render_cmd->parsed()) return pv::app::run_render_command(render);
        if (replay_cmd->parsed()) {
            if (replay.cl_device.empty()) replay.cl_device = info.cl_device;
            return pv::app::run_replay_command(replay);
        }
        if (show_info) return pv::app::print_device_report(std::cout, info);
        if (probe_xr) {
            const pv::xr::RuntimeProbe probe = pv::xr::probe_runtime();
            std::cout << "OpenXR: " << probe.detail << '\n';
            return probe.present ? 0 : 3;
        }
        // No mode named: OpenXR when a runtime is active, else the desktop simulator when there is a
        // display, else the headless demo: the demo painting replayed into demo.png.
        return pv::app::run_session(session, [] {
            pv::app::ScriptReplayOptions demo;
            demo.script = pv::data_root() + "/assets/strokes/demo.json";
            demo.png = "demo.png";
            demo.cl_device = fallback_info.cl_device;
            std::cout << "PolyVox " << POLYVOX_VERSION
                      << ": no headset and no display; replaying the demo painting\n";
            return pv::app::run_script_replay(demo);
        });
    } catch (const std::exception& e) {
        std::cerr << "polyvox: " << e.what() << '\n';
        return 1;
    }
}
