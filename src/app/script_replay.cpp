// script_replay.cpp — a stroke script's commands through the Engine, then its outputs. Every
// output is checked, and the image's size and camera read, before the script runs; after it each
// output is written on its own (atomically), so one that fails loses none of the others.
#include "script_replay.h"

#include <iostream>
#include <optional>
#include <sstream>

#include "cli_numbers.h"
#include "frame_sources.h"
#include "polyvox/core/files.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"
#include "polyvox/render/renderer.h"
#include "polyvox/voxel_state/surface_voxels.h"

namespace pv::app {
namespace {

// --size and --camera, read before the script runs.
struct ImageOptions {
    int w = 0, h = 0;
    std::vector<float> camera;  // empty: framed
};

ImageOptions image_options(const ScriptReplayOptions& o) {
    ImageOptions image;
    int& w = image.w;
    int& h = image.h;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw std::invalid_argument("--size must be WxH, e.g. 960x540, not \"" + o.size + "\"");
    if (!o.camera.empty()) {
        const std::vector<float> c = parse_numbers(o.camera, "--camera");
        if (c.size() != 6 && c.size() != 7)
            throw std::invalid_argument("--camera needs EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES]");
        image.camera = c;
    }
    return image;
}

void write_png(interchange::Engine& engine, const ScriptReplayOptions& o, const ImageOptions& view) {
    const int w = view.w, h = view.h;
    const render::Scene scene = painting_scene(engine);
    glm::vec3 eye = scene.eye, target = scene.target;
    float fovy = scene.fovy;
    if (!view.camera.empty()) {
        const std::vector<float>& c = view.camera;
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
    const render::ClipPlanes clip = render::clip_planes_for(frame, engine.state(), eye);
    renderer.draw(render::look_at(eye, target, fovy, w, h, clip.near, clip.far), frame);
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
        // From the tree's nodes, not its voxels: a SOLID root at depth 20 is one node, 2^60 voxels.
        const auto box = filled_bounds(snapshot, engine.state().root(l.svo), engine.state().depth(l.svo));
        if (!box) continue;
        // The box of the filled voxels' centres (what the framing has always used).
        const glm::dvec3 lo_c = box->lo + 0.5, hi_c = box->hi - 0.5;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner(c & 1 ? hi_c.x : lo_c.x, c & 2 ? hi_c.y : lo_c.y, c & 4 ? hi_c.z : lo_c.z);
            const glm::vec3 p = interchange::world_from_layer(l, corner);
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

int run_script_replay(const ScriptReplayOptions& o) {
    check_outputs({{"--png", o.png}, {"--voxels", o.voxels}, {"--out", o.out}});
    const std::optional<ImageOptions> image = o.png.empty() ? std::nullopt : std::optional(image_options(o));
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
    int failed = 0;
    if (!o.voxels.empty() && !write_output("--voxels", [&] {
            std::ostringstream csv;
            interchange::write_voxels_csv(engine, csv);
            write_file_atomically(o.voxels, csv.str());
            std::cout << "Wrote " << o.voxels << std::endl;
        }))
        ++failed;
    if (image && !write_output("--png", [&] {
            write_png(engine, o, *image);
            std::cout << "Wrote " << o.png << std::endl;
        }))
        ++failed;
    if (!o.out.empty() && !write_output("--out", [&] {
            interchange::save_engine_scene(engine, o.out);
            std::cout << "Wrote " << o.out << std::endl;
        }))
        ++failed;
    if (failed > 0) {
        std::cerr << "polyvox replay: " << failed << (failed == 1 ? " file" : " files")
                  << " asked for could not be written (see above); exit status 1" << std::endl;
        return 1;
    }
    return s.failed ? 2 : 0;
}

}  // namespace pv::app
