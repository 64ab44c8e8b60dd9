// session_modes.cpp — the command line of an interactive session and the choice of mode:
// OpenXR when a runtime is active, else the desktop window when there is a display, else the
// caller's fallback (the headless demo) — but never in place of what only a session does
// (--recover, --voxels, --eye-shots): those say that they need a window or a headset.
#include "session_modes.h"

#include <glad/gl.h>
// glad's header first: GLFW_INCLUDE_NONE keeps GLFW from pulling in the system GL header.
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "frame_sources.h"
#include "polyvox/gl/window_gl.h"
#include "polyvox/interchange/session.h"
#include "polyvox/render/resolution_scale.h"
#include "polyvox/xr/runtime_probe.h"
#include "polyvox/xr/xr_check.h"
#include "stop_signals.h"

namespace pv::app {
namespace {

bool has_display() {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

std::string recovery_file_of(const SessionOptions& o) {
    const char* home = std::getenv("HOME");
    const std::filesystem::path documents =
        o.documents.empty() ? std::filesystem::path(home && *home ? home : ".") / "PolyVox"
                            : std::filesystem::path(o.documents);
    return (documents / "recovery.pvox").string();
}

// What the headless demo cannot do for the options given, as an error; empty when it can.
std::string needs_a_session(const SessionOptions& o, const std::string& why_not_xr) {
    const std::string neither =
        " needs the desktop window (DISPLAY or WAYLAND_DISPLAY) or an OpenXR runtime, and there is "
        "neither (OpenXR: " +
        why_not_xr + ")";
    if (o.recover) {
        const std::string file = recovery_file_of(o);
        return "--recover: restoring the autosaved painting" + neither + "; the recovery file " + file +
               " is left as it is (it is a scene file: `polyvox export " + file +
               " --out painting.glb` reads it headless)";
    }
    if (!o.voxels.empty()) return "--voxels" + neither;
    if (!o.eye_shots.empty()) return "--eye-shots" + neither;
    return "";
}

// Adaptive resolution against the display's refresh rate (60 Hz when unknown), unless pinned:
// what both window modes draw with.
void adapt_to_display(const SessionOptions& o, interchange::PaintingSession& world) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
    world.renderer().set_resolution_policy(render::parse_resolution_scale(
        o.render_scale, render::frame_budget_ms(mode != nullptr ? mode->refreshRate : 0)));
}

}  // namespace

bool session_options_given(const SessionOptions& o) {
    return o.mode != SessionMode::kAuto || o.frames > 0 || !o.input_log.empty() || !o.eye_shots.empty();
}

int run_session(const SessionOptions& o, int (*fallback)()) {
    const StopSignals signals;  // SIGTERM, SIGINT, SIGHUP end the run cleanly from here on
    std::string why_not_xr;
    bool use_xr = false;
    const bool windowed = o.mode == SessionMode::kDesktop || o.mode == SessionMode::kSimulateXr;
    if (!windowed) {
        const xr::RuntimeProbe probe = xr::probe_runtime();
        use_xr = probe.present;
        if (!use_xr) why_not_xr = probe.detail;
        if (!use_xr && o.mode == SessionMode::kXr) throw std::runtime_error("--xr: " + probe.detail);
    } else {
        why_not_xr = o.mode == SessionMode::kDesktop ? "--desktop was given" : "--simulate-xr was given";
    }
    if (!use_xr && !has_display()) {
        if (o.mode == SessionMode::kAuto && fallback != nullptr) {
            // The demo paints its own picture: it must not stand in for what was asked of a session.
            if (const std::string needs = needs_a_session(o, why_not_xr); !needs.empty())
                throw std::runtime_error(needs);
            say("polyvox: OpenXR not used (" + why_not_xr + ") and no display for the desktop window");
            const int rc = fallback();
            return stop_requested() ? signal_exit_status(stop_signal()) : rc;
        }
        throw std::runtime_error(
            "the desktop window needs a display (DISPLAY or WAYLAND_DISPLAY); OpenXR not used: " +
            why_not_xr);
    }
    const bool simulate = o.mode == SessionMode::kSimulateXr;
    if (!use_xr)
        say("polyvox: OpenXR not used (" + why_not_xr + "); " +
            (simulate ? "simulating the headset in a window" : "painting in the desktop window"));
    // Before the window: a mistake in an output's name costs nothing yet.
    check_outputs({{"--voxels", o.voxels},
                   {"--input-log", o.input_log},
                   {"--eye-shots", o.eye_shots.empty() ? "" : o.eye_shots + "-left.png"}});

    gl::WindowGl window(use_xr ? 640 : 1280, use_xr ? 360 : 720,
                        use_xr     ? "PolyVox (XR mirror)"
                        : simulate ? "PolyVox (simulated XR)"
                                   : "PolyVox");
    // The desktop window has its own screen-space interface instead of the world panel.
    const bool world_menu = use_xr || simulate;
    const std::unique_ptr<interchange::PaintingSession> world =
        make_session(o.scene, o.cl_device, o.recover, o.documents, o.autosave_s, true, true, world_menu);
    Autosave autosave(*world);
    auto run_window = [&] {
        adapt_to_display(o, *world);
        return simulate ? run_simulated_xr(o, window, *world, autosave)
                        : run_desktop(o, window, *world, autosave);
    };
    int rc = 0;
    try {
        if (!use_xr) {
            rc = run_window();
        } else {
            try {
                rc = run_xr(o, window, *world, autosave);
            } catch (const xr::XrError& e) {
                if (o.mode != SessionMode::kAuto || !xr::means_no_runtime(e.result())) throw;
                say(std::string("polyvox: OpenXR not used (") + e.what() + "); using the desktop window");
                world->drop_world_menu();
                adapt_to_display(o, *world);
                rc = run_desktop(o, window, *world, autosave);
            }
        }
    } catch (const std::exception&) {
        autosave.save_now();  // main reports the error and exits 1; the painting is kept
        throw;
    }
    // A signal after the mode's last frame: the mode did not see it, so the file is written here.
    bool recovery_written = true;
    const bool signalled = stop_requested() && world->dirty();
    if (signalled) recovery_written = autosave.save_now();
    const bool voxels_failed =
        !o.voxels.empty() && !write_output("--voxels", [&] { write_voxels(*world, o.voxels); });
    // A signal while --voxels was written: the recovery file is named as for any signal.
    if (!signalled) recovery_written = stop_requested() ? autosave.save_now() : autosave.save_at_end("");
    if (stop_requested()) {
        rc = signal_exit_status(stop_signal());
        say("polyvox: stopped by " + signal_name(stop_signal()) + "; exit status " + std::to_string(rc));
    } else if (rc == kExitRuntimeLost) {
        say("polyvox: the OpenXR runtime was lost and did not come back; the outputs asked for are written; "
            "exit status " +
            std::to_string(rc));
    } else if (rc == 0 && (voxels_failed || !recovery_written)) {
        rc = 1;
        std::cerr << "polyvox: " << (voxels_failed ? "--voxels" : "the recovery file")
                  << " could not be written (see above); exit status 1" << std::endl;
    }
    return rc;
}

}  // namespace pv::app
