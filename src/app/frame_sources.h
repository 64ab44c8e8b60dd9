// frame_sources.h — what every mode adapter shares: the session it paints into, its autosave, the
// input log, the view from a head pose, and the outputs asked for on the command line (--voxels).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "polyvox/gl/eye_view.h"
#include "polyvox/input/input_frame.h"
#include "polyvox/input/input_mapping.h"
#include "polyvox/interchange/session.h"

namespace pv::app {

void say(const std::string& line);

// One JSON line a frame: the input, the source's state and each hand's stroke event.
class InputLog {
public:
    explicit InputLog(const std::string& path);  // empty: no log
    void write(const input::InputFrame& frame, const std::string& state);

private:
    std::optional<std::ofstream> out_;
    std::array<input::HandMapping, input::kHandCount> mappings_{};
};

// The painting session, made with the GL context current. It lives outside any XR session, so
// rebuilding a lost session keeps the painting. `scene`: a stroke script, a .pvox, or empty;
// `documents`: where Save and the recovery file go (empty: ~/PolyVox). Its own autosave timer is
// off: the modes run Autosave below.
std::unique_ptr<interchange::PaintingSession> make_session(const std::string& scene,
                                                           const std::string& cl_device, bool recover,
                                                           const std::string& documents = "");

// The autosave, on the frame loop's clock (in replay that is timeline time, so it is
// deterministic): after a frame, once `interval_s` (0: never) has passed since the last one, the
// painting has unsaved changes and no stroke is open, the recovery file is written and one line
// says so: "polyvox: autosave after N frames: wrote PATH" (N frames ticked; the file holds them).
class Autosave {
public:
    Autosave(interchange::PaintingSession& session, double interval_s);
    void after_frame(float dt_s, uint64_t frames_done);
    // Now (a signal, a lost runtime, an error): writes the recovery file if the painting changed
    // and says where it is, in one line. Never throws; a write error is reported.
    void save_now();
    std::filesystem::path path() const;

private:
    interchange::PaintingSession& session_;
    double interval_s_;
    double since_s_ = 0.0;
    bool wrote_ = false;  // this run wrote the recovery file at least once
};

// --voxels: every filled voxel as CSV, and where each layer is (so a reader can place them).
void write_voxels(interchange::PaintingSession& session, const std::string& path);

// Where the desktop and replay views look from when the input has no head pose.
inline constexpr glm::vec3 kFallbackEye{0.0f, 1.6f, 0.6f};
inline constexpr glm::vec3 kFallbackTarget{0.0f, 1.0f, -0.6f};

// The view from the input's head pose (or the fallback), for a width x height viewport.
gl::EyeView head_view(const input::InputFrame& frame, int width, int height);

}  // namespace pv::app
