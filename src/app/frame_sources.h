// frame_sources.h — what every mode adapter shares: the session it paints into, its autosave, the
// input log, the view from a head pose, and the outputs asked for on the command line (--voxels).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "polyvox/gl/eye_view.h"
#include "polyvox/input/input_frame.h"
#include "polyvox/input/input_mapping.h"
#include "polyvox/interchange/session.h"

namespace pv::app {

void say(const std::string& line);

// One JSON line a frame: the input, the source's state and each hand's stroke event. Streamed
// (flushed each frame, so a killed run leaves what it saw), not written atomically. A write that
// fails (a full disk) is reported once, on stderr, and the log stops there; failed() says so.
class InputLog {
public:
    explicit InputLog(const std::string& path);  // empty: no log
    void write(const input::InputFrame& frame, const std::string& state);
    bool failed() const { return failed_; }

private:
    std::string path_;
    std::optional<std::ofstream> out_;
    std::array<input::HandMapping, input::kHandCount> mappings_{};
    bool failed_ = false;
};

// The painting session, made with the GL context current. It lives outside any XR session, so
// rebuilding a lost session keeps the painting. `scene`: a stroke script, a .pvox, or empty;
// `documents`: where Save and the recovery file go (empty: ~/PolyVox); `autosave_s`: the
// session's autosave interval on the frames' clock (0: never); `keep_recovery`: false for a run
// that must not read, move or write any recovery file (a replay without --documents);
// `world_menu`: the menu panel in the world (false: the desktop window's own interface).
std::unique_ptr<interchange::PaintingSession> make_session(
    const std::string& scene, const std::string& cl_device, bool recover, const std::string& documents,
    double autosave_s, bool keep_recovery = true, bool prebuild_tools = false, bool world_menu = true);

// What the modes say about the recovery file. The session owns the autosave timer (in replay it
// runs on timeline time, so it is deterministic); after each frame that autosaved, one line says
// so: "polyvox: autosave after N frames: wrote PATH" (N frames ticked; the file holds them).
class Autosave {
public:
    explicit Autosave(interchange::PaintingSession& session);
    void after_frame(const interchange::FrameReport& report, uint64_t frames_done);
    // Now (a signal, a lost runtime, an error): writes the recovery file if the painting changed
    // and says where it is, in one line. Never throws; a write error is reported, and false
    // returned.
    bool save_now();
    // At a normal end: writes the recovery file if the painting changed since the last autosave,
    // silently. When it cannot be written, one line on stderr says so and where the painting
    // still is (`elsewhere`: an output written this run that holds it, or empty), and it returns
    // false: the run must exit non-zero.
    bool save_at_end(const std::string& elsewhere);
    std::filesystem::path path() const;

private:
    std::string where_else(const std::string& elsewhere) const;

    interchange::PaintingSession& session_;
    bool wrote_ = false;        // this run wrote the recovery file at least once
    uint64_t wrote_after_ = 0;  // the frames its last autosave held
};

// --voxels: every filled voxel as CSV (written atomically, core/files.h), and where each layer
// is (so a reader can place them). Throws naming the file when it cannot be written.
void write_voxels(interchange::PaintingSession& session, const std::string& path);

// Checks, before a run starts, that each output asked for could be written (core/files.h
// check_output_path); `outputs` pairs the option ("--png") with its path, empty ones skipped.
// Throws naming the option and the file.
void check_outputs(std::initializer_list<std::pair<const char*, std::string>> outputs);

// Writes one output asked for on the command line. A failure is reported in one line on stderr
// naming the option and the file ("polyvox: --png: PATH: writing failed: File too large") rather
// than thrown, so the outputs after it are still written. Returns whether it was written.
bool write_output(const char* option, const std::function<void()>& write);

// Where the desktop and replay views look from when the input has no head pose.
inline constexpr glm::vec3 kFallbackEye{0.0f, 1.6f, 0.6f};
inline constexpr glm::vec3 kFallbackTarget{0.0f, 1.0f, -0.6f};

// The view from the input's head pose (or the fallback), for a width x height viewport, with
// the frame's clip planes (FrameStart::clip).
gl::EyeView head_view(const input::InputFrame& frame, int width, int height, render::ClipPlanes clip);

}  // namespace pv::app
