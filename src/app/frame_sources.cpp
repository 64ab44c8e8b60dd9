#include "frame_sources.h"

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "polyvox/core/files.h"
#include "polyvox/input/input_script.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/render/view.h"

namespace pv::app {

void say(const std::string& line) { std::cout << line << std::endl; }

InputLog::InputLog(const std::string& path) : path_(path) {
    if (path.empty()) return;
    check_output_path(path, "--input-log");  // not a FIFO, which would block the open
    report_file_size_limit_as_error();
    out_.emplace(path, std::ios::trunc);
    if (!*out_) throw std::runtime_error("--input-log: cannot write " + path);
}

void InputLog::write(const input::InputFrame& f, const std::string& state) {
    for (int h = 0; h < input::kHandCount; ++h) mappings_[h].update(f.hands[h], f.focused);
    if (!out_ || failed_) return;
    *out_ << input::input_log_line(f, state, input::to_string(mappings_[0].event),
                                   input::to_string(mappings_[1].event))
          << '\n';
    out_->flush();  // a killed run still leaves what it saw
    if (!*out_) {
        failed_ = true;
        std::cerr << "polyvox: --input-log: " << path_
                  << ": writing failed (is the disk full?); the log ends before frame " << f.frame
                  << std::endl;
    }
}

std::unique_ptr<interchange::PaintingSession> make_session(const std::string& scene,
                                                           const std::string& cl_device, bool recover,
                                                           const std::string& documents, double autosave_s,
                                                           bool keep_recovery, bool prebuild_tools,
                                                           bool world_menu) {
    if (scene.rfind("builtin:", 0) == 0)
        throw std::invalid_argument(
            "--scene " + scene +
            ": built-in scenes are for `polyvox render`; a session starts from a stroke script "
            "(e.g. assets/strokes/sphere.json), a .pvox file, or an empty canvas");
    interchange::PaintingSessionDesc desc;
    desc.cl_device = cl_device;
    desc.script = scene;
    desc.recover = recover;
    desc.documents = documents;
    desc.autosave_s = autosave_s;
    desc.recovery = keep_recovery;
    desc.prebuild_tools = prebuild_tools;
    desc.menu = world_menu;
    return std::make_unique<interchange::PaintingSession>(desc);
}

Autosave::Autosave(interchange::PaintingSession& session) : session_(session) {}

std::filesystem::path Autosave::path() const { return session_.recovery_path(); }

void Autosave::after_frame(const interchange::FrameReport& report, uint64_t frames_done) {
    if (report.autosaved) {
        wrote_ = true;
        wrote_after_ = frames_done;
        say("polyvox: autosave after " + std::to_string(frames_done) + " frames: wrote " + path().string());
    }
    if (!report.autosave_error.empty()) say("polyvox: autosave failed: " + report.autosave_error);
}

bool Autosave::save_now() {
    if (!session_.keeps_recovery()) {
        say("polyvox: this run keeps no recovery file (a replay keeps one only with --documents)");
        return true;
    }
    try {
        if (session_.save_recovery()) {
            wrote_ = true;
            wrote_after_ = 0;  // the frame count is the mode's to say
            say("polyvox: saved the painting to the recovery file " + path().string() +
                " (start with --recover to restore it)");
        } else if (wrote_) {
            say("polyvox: the recovery file " + path().string() +
                " holds the painting (nothing changed since its last autosave; --recover restores it)");
        } else {
            say("polyvox: the painting has not changed; no recovery file written (it would be " +
                path().string() + ")");
        }
    } catch (const std::exception& e) {
        say("polyvox: the recovery file " + path().string() + " could not be written: " + e.what() +
            where_else(""));
        return false;
    }
    return true;
}

bool Autosave::save_at_end(const std::string& elsewhere) {
    try {
        if (session_.save_recovery()) {
            wrote_ = true;
            wrote_after_ = 0;
        }
        return true;
    } catch (const std::exception& e) {
        std::cerr << "polyvox: the recovery file " << path().string() << " could not be written: " << e.what()
                  << where_else(elsewhere) << std::endl;
        return false;
    }
}

std::string Autosave::where_else(const std::string& elsewhere) const {
    std::string where;
    if (wrote_)
        where = "; it still holds the painting as this run last saved it" +
                (wrote_after_ > 0 ? " (after " + std::to_string(wrote_after_) + " frames)" : std::string());
    if (!elsewhere.empty()) return where + "; the painting is in " + elsewhere;
    return where.empty() ? "; the painting is not saved anywhere" : where + " (what came after is not saved)";
}

void check_outputs(std::initializer_list<std::pair<const char*, std::string>> outputs) {
    for (const auto& [option, path] : outputs)
        if (!path.empty()) check_output_path(path, option);
}

bool write_output(const char* option, const std::function<void()>& write) {
    try {
        write();
        return true;
    } catch (const std::exception& e) {
        std::cerr << "polyvox: " << option << ": " << e.what() << std::endl;
        return false;
    }
}

void write_voxels(interchange::PaintingSession& session, const std::string& path) {
    if (path.empty()) return;
    std::ostringstream csv;
    interchange::write_voxels_csv(session.engine(), csv);
    write_file_atomically(path, csv.str());
    say("polyvox: wrote " + path);
    for (const interchange::Layer& l : session.engine().layers()) {
        char line[256];
        std::snprintf(
            line, sizeof line,
            "polyvox: layer %u position %.6f %.6f %.6f orientation %.6f %.6f %.6f %.6f voxel_size %.6f",
            l.id.value, l.position.x, l.position.y, l.position.z, l.orientation.w, l.orientation.x,
            l.orientation.y, l.orientation.z, l.voxel_size);
        say(line);
    }
}

gl::EyeView head_view(const input::InputFrame& f, int w, int h, render::ClipPlanes clip) {
    if (!f.head_valid) return render::look_at(kFallbackEye, kFallbackTarget, 1.0f, w, h, clip.near, clip.far);
    gl::EyeView v;
    v.view = glm::inverse(input::to_matrix(f.head));
    v.projection = glm::perspective(1.0f, float(w) / float(h), clip.near, clip.far);
    v.width = w;
    v.height = h;
    return v;
}

}  // namespace pv::app
