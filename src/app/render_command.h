// render_command.h — `polyvox render`: draws a scene with the Renderer, headless into a PNG
// (EGL, no X server) or in a GLFW window.
#pragma once

#include <cstdint>
#include <string>

// CLI11 is declared, not included: it is heavy to compile, and only the files that build the
// command line (main.cpp and the commands' own .cpp files) need it whole.
namespace CLI {
class App;
}  // namespace CLI

namespace pv::app {

struct RenderOptions {
    std::string scene = "builtin:painted";  // builtin:NAME or a stroke script (JSON)
    std::string camera;                     // EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES]; empty: the scene's own
    std::string size = "960x540";           // WxH, per eye
    std::string out = "render.png";
    std::string brush;    // X,Y,Z,DIAMETER[,R,G,B]: a brush preview, world metres
    int selected = -1;    // SVO whose box outline is drawn
    bool stereo = false;  // two eyes side by side, 64 mm apart
    bool no_grid = false;
    bool visits = false;    // nodes visited per pixel instead of colour
    bool window = false;    // show in a window (needs a display) instead of a PNG
    std::string cl_device;  // as --cl-device
};

// Adds the `render` subcommand to `app`, filling `options`.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Returns the process exit code; throws on errors (main prints them).
int run_render_command(const RenderOptions& options);

}  // namespace pv::app
