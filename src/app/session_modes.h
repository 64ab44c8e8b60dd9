// session_modes.h — `polyvox` with a headset (OpenXR), in the desktop window, or `polyvox replay`
// (input from a timeline file). All three produce the same InputFrame each frame.
#pragma once

#include <string>

// CLI11 is declared, not included: it is heavy to compile, and only the files that build the
// command line (main.cpp and the commands' own .cpp files) need it whole.
namespace CLI {
class App;
}  // namespace CLI

namespace pv::gl {
class WindowGl;
}
namespace pv::interchange {
class PaintingSession;
}

namespace pv::app {

class Autosave;

// Exit statuses of a session or a replay (docs/xr.md, "When things go wrong"): 0 a normal end; 1 an
// error (main prints it); 128 + N stopped by signal N (signal_exit_status); this one when the
// OpenXR runtime was lost and no new session could be built. The painting is saved in each case.
inline constexpr int kExitRuntimeLost = 3;

// kDesktop: painting with the mouse (desktop_mode.cpp); kSimulateXr: the headset simulated with
// mouse and keyboard, for trying the XR controls (simulate_xr_mode.cpp).
enum class SessionMode { kAuto, kXr, kDesktop, kSimulateXr };

struct SessionOptions {
    SessionMode mode = SessionMode::kAuto;  // auto: OpenXR when a runtime is active, else desktop
    int frames = 0;                         // 0: until the window closes or the runtime ends it
    std::string input_log;                  // JSON lines, one per frame
    std::string eye_shots;                  // PREFIX: PREFIX-left.png / -right.png of the last frame drawn
    std::string scene;                      // a stroke script or .pvox to start from; empty: a canvas
    int eye_width = 0;                      // XR: cap the swapchain width (0: runtime's recommendation)
    std::string cl_device;
    std::string voxels;                 // CSV of every filled voxel, written on exit
    bool recover = false;               // start from the autosaved recovery file
    std::string documents;              // where Save and the recovery file go; empty: ~/PolyVox
    double autosave_s = 180.0;          // seconds between autosaves; 0: never (a signal still saves)
    std::string render_scale = "auto";  // the trace's scale: auto (adaptive) or pinned, 0.35..1
};

// Adds --frames, --input-log, --desktop, --simulate-xr, --xr, --eye-shots, --scene, --voxels, --recover,
// --eye-width, --documents, --autosave, --render-scale to `app`.
void add_session_options(CLI::App& app, SessionOptions& options);
bool session_options_given(const SessionOptions& options);

// Returns the exit code; throws on errors (main prints them). `fallback` runs when neither XR nor a
// display is available in auto mode (the device report).
int run_session(const SessionOptions& options, int (*fallback)());

struct ReplayOptions {
    std::string timeline;  // a stroke script or an input timeline
    int frames = 0;        // 0: the timeline's length at `fps`
    double fps = 20.0;
    std::string input_log;
    std::string png;  // the painting (a timeline: the last frame, seen from the scripted head)
    std::string camera;
    std::string voxels;
    std::string out;    // scene file
    std::string scene;  // a timeline's starting painting
    std::string size = "960x540";
    std::string cl_device;
    std::string documents;      // timeline: where the recovery file goes; empty: ~/PolyVox
    double autosave_s = 180.0;  // timeline: autosave interval in timeline seconds; 0: never
};
// The two interactive modes, on a window whose GL context is current (for XR, the mirror). Each
// returns the exit status; after a stop signal or a lost runtime it has saved the recovery file.
int run_xr(const SessionOptions& options, gl::WindowGl& window, interchange::PaintingSession& session,
           Autosave& autosave);
int run_desktop(const SessionOptions& options, gl::WindowGl& window, interchange::PaintingSession& session,
                Autosave& autosave);
int run_simulated_xr(const SessionOptions& options, gl::WindowGl& window,
                     interchange::PaintingSession& session, Autosave& autosave);

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& options);
int run_replay_command(const ReplayOptions& options);

}  // namespace pv::app
