#include "script_replay.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_numbers.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"
#include "polyvox/render/renderer.h"
#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv::app {
namespace {

void write_png(interchange::Engine& engine, const ScriptReplayOptions& o) {
    int w = 0, h = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw std::invalid_argument("--size must be WxH, e.g. 960x540, not \"" + o.size + "\"");
    const render::Scene scene = painting_scene(engine);
    glm::vec3 eye = scene.eye, target = scene.target;
    float fovy = scene.fovy;
    if (!o.camera.empty()) {
        const std::vector<float> c = parse_numbers(o.camera, "--camera");
        if (c.size() != 6 && c.size() != 7)
            throw std::invalid_argument("--camera needs EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES]");
        eye = {c[0], c[1], c[2]};
        target = {c[3], c[4], c[5]};
        if (c.size() == 7) fovy = glm::radians(c[6]);
    }
    gl::HeadlessGl gl;
    render::Renderer renderer(engine.state());
    render::FrameDesc frame;
    frame.svos = scene.svos;
    gl::OffscreenTarget image(w, h);
    image.bind();
    renderer.upload();
    renderer.draw(render::look_at(eye, target, fovy, w, h), frame);
    renderer.end_frame();
    gl::write_png_rgba8(o.png, image.width(), image.height(), image.read_rgba(), true);
}

}  // namespace

render::Scene painting_scene(interchange::Engine& engine) {
    render::Scene scene;
    for (const interchange::Layer& l : engine.layers())
        if (l.visible) scene.svos.push_back({l.svo, l.position, l.orientation, l.voxel_size});
    // Frame every filled voxel of the visible layers: from the front, a little above.
    glm::vec3 lo(1e30f), hi(-1e30f);
    const VoxelStateSnapshot snapshot = engine.state().snapshot();
    for (const interchange::Layer& l : engine.layers()) {
        if (!l.visible) continue;
        for (const LeafVoxel& v :
             leaf_voxels(snapshot, engine.state().root(l.svo), engine.state().depth(l.svo))) {
            const glm::vec3 p = interchange::world_from_layer(l, glm::vec3(v.i, v.j, v.k) + 0.5f);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    scene.target = 0.5f * (lo + hi);
    scene.fovy = 1.0f;
    const float radius = std::max(0.5f * glm::length(hi - lo), 0.05f);
    scene.eye =
        scene.target + glm::normalize(glm::vec3(0.35f, 0.45f, 1.0f)) * (radius / std::tan(0.5f) * 1.15f);
    return scene;
}

std::unique_ptr<interchange::Engine> load_painting(cl::Runtime& runtime, const std::string& path) {
    if (path.size() > 5 && path.substr(path.size() - 5) == ".pvox") {
        auto engine = std::make_unique<interchange::Engine>(runtime);
        interchange::open_scene_file(*engine, path);
        return engine;
    }
    const interchange::ReplayScript script = interchange::load_replay(path);
    auto engine = std::make_unique<interchange::Engine>(runtime, script.engine);
    interchange::replay(*engine, script, std::cerr, false);
    return engine;
}

bool is_stroke_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) return false;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        return j.is_object() && j.contains("polyvox_replay");
    } catch (const nlohmann::json::exception&) {
        return false;
    }
}

int run_script_replay(const ScriptReplayOptions& o) {
    const interchange::ReplayScript script = interchange::load_replay(o.script);
    cl::Runtime runtime = cl::Runtime::create(o.cl_device);
    interchange::Engine engine(runtime, script.engine);  // not load_painting: this run reports its summary
    std::ostream& log = std::cerr;
    const interchange::ReplaySummary s = interchange::replay(engine, script, log, !o.quiet);
    std::cout << "polyvox replay: " << o.script << ": " << s.strokes << " strokes, " << s.segments
              << " segments in " << s.seconds << " s (" << s.ms_per_segment() << " ms per segment), "
              << s.used_nodes << " nodes used of " << engine.state().capacity() << ", "
              << engine.layers().size() << " layers"
              << (s.failed ? ", " + std::to_string(s.failed) + " commands refused (see above)"
                           : std::string())
              << '\n';
    if (!o.voxels.empty()) {
        std::ofstream out(o.voxels);
        if (!out) throw std::runtime_error("--voxels: cannot write " + o.voxels);
        interchange::write_voxels_csv(engine, out);
        if (!out) throw std::runtime_error("--voxels: writing " + o.voxels + " failed");
        std::cout << "Wrote " << o.voxels << '\n';
    }
    if (!o.png.empty()) {
        write_png(engine, o);
        std::cout << "Wrote " << o.png << '\n';
    }
    if (!o.out.empty()) {
        interchange::save_engine_scene(engine, o.out);
        std::cout << "Wrote " << o.out << '\n';
    }
    return s.failed ? 2 : 0;
}

}  // namespace pv::app
