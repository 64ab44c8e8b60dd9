#include "frame_sources.h"

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <stdexcept>

#include "polyvox/input/input_script.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/render/view.h"

namespace pv::app {

void say(const std::string& line) { std::cout << line << std::endl; }

InputLog::InputLog(const std::string& path) {
    if (path.empty()) return;
    out_.emplace(path, std::ios::trunc);
    if (!*out_) throw std::runtime_error("cannot write the input log " + path);
}

void InputLog::write(const input::InputFrame& f, const std::string& state) {
    for (int h = 0; h < input::kHandCount; ++h) mappings_[h].update(f.hands[h], f.focused);
    if (!out_) return;
    *out_ << input::input_log_line(f, state, input::to_string(mappings_[0].event),
                                   input::to_string(mappings_[1].event))
          << '\n';
    out_->flush();  // a killed run still leaves what it saw
}

std::unique_ptr<interchange::PaintingSession> make_session(const std::string& scene,
                                                           const std::string& cl_device, bool recover,
                                                           const std::string& documents) {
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
    desc.autosave_s = 0.0;  // Autosave runs it, so it can say which frame each file holds
    return std::make_unique<interchange::PaintingSession>(desc);
}

Autosave::Autosave(interchange::PaintingSession& session, double interval_s)
    : session_(session), interval_s_(interval_s) {}

std::filesystem::path Autosave::path() const { return session_.recovery_path(); }

void Autosave::after_frame(float dt_s, uint64_t frames_done) {
    since_s_ += dt_s;
    if (interval_s_ <= 0.0 || since_s_ < interval_s_ || !session_.dirty() ||
        session_.engine().history().stroke_open())
        return;
    since_s_ = 0.0;
    try {
        if (session_.save_recovery()) {
            wrote_ = true;
            say("polyvox: autosave after " + std::to_string(frames_done) + " frames: wrote " +
                path().string());
        }
    } catch (const std::exception& e) {
        say(std::string("polyvox: autosave failed: ") + e.what());
    }
}

void Autosave::save_now() {
    try {
        if (session_.save_recovery()) {
            wrote_ = true;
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
        say("polyvox: the recovery file " + path().string() + " could not be written: " + e.what());
    }
}

void write_voxels(interchange::PaintingSession& session, const std::string& path) {
    if (path.empty()) return;
    std::ofstream out(path);
    interchange::write_voxels_csv(session.engine(), out);
    if (!out) throw std::runtime_error("--voxels: cannot write " + path);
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

gl::EyeView head_view(const input::InputFrame& f, int w, int h) {
    if (!f.head_valid) return render::look_at(kFallbackEye, kFallbackTarget, 1.0f, w, h);
    gl::EyeView v;
    v.view = glm::inverse(input::to_matrix(f.head));
    v.projection = glm::perspective(1.0f, float(w) / float(h), 0.05f, 1000.0f);
    v.width = w;
    v.height = h;
    return v;
}

}  // namespace pv::app
