#include "render_command.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin_scenes.h"
#include "cli_numbers.h"
#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/gl/png_writer.h"
#include "polyvox/gl/window_gl.h"
#include "polyvox/render/renderer.h"
#include "polyvox/render/trace_constants.h"
#include "script_replay.h"

namespace pv::app {
namespace {

// What --select may name: "no SVO", "1 SVO (0 to 0)", "3 SVOs (0 to 2)".
std::string svos_text(size_t n) {
    if (n == 0) return "no SVO";
    return std::to_string(n) + (n == 1 ? " SVO" : " SVOs") + " (0 to " + std::to_string(n - 1) + ")";
}

struct Camera {
    glm::vec3 eye, target;
    float fovy;
};

// The two eyes 64 mm apart along the camera's right axis, or the one centre eye.
// `clip`: planes that hold the scene (render::clip_planes_for).
std::vector<render::View> eye_views(const Camera& cam, int w, int h, bool stereo, render::ClipPlanes clip) {
    if (!stereo) return {render::look_at(cam.eye, cam.target, cam.fovy, w, h, clip.near, clip.far)};
    const render::View centre = render::look_at(cam.eye, cam.target, cam.fovy, w, h, clip.near, clip.far);
    const glm::vec3 right = glm::vec3(glm::inverse(centre.view)[0]);
    std::vector<render::View> views;
    for (int e = 0; e < 2; ++e) {
        const glm::vec3 offset = right * (e == 0 ? -0.032f : 0.032f);
        render::View v =
            render::look_at(cam.eye + offset, cam.target + offset, cam.fovy, w, h, clip.near, clip.far);
        v.x = e * w;
        views.push_back(v);
    }
    return views;
}

int run_window(render::Renderer& renderer, const VoxelState& state, const render::FrameDesc& frame,
               Camera cam) {
    // The context already exists (made before the renderer); orbit with the left button, zoom with the wheel.
    GLFWwindow* window = glfwGetCurrentContext();
    static double scroll = 0.0;
    glfwSetScrollCallback(window, [](GLFWwindow*, double, double dy) { scroll += dy; });
    double last_x = 0.0, last_y = 0.0;
    glfwGetCursorPos(window, &last_x, &last_y);
    while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window, &x, &y);
        glm::vec3 arm = cam.eye - cam.target;
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            arm = glm::angleAxis(float(last_x - x) * 0.005f, glm::vec3(0, 1, 0)) * arm;
            const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), arm));
            arm = glm::angleAxis(float(last_y - y) * 0.005f, right) * arm;
        }
        arm *= float(std::pow(0.9, scroll));
        scroll = 0.0;
        cam.eye = cam.target + arm;
        last_x = x, last_y = y;
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        if (w > 0 && h > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            renderer.upload();
            const render::ClipPlanes clip = render::clip_planes_for(frame, state, cam.eye);
            renderer.draw(render::look_at(cam.eye, cam.target, cam.fovy, w, h, clip.near, clip.far), frame);
            renderer.end_frame();
        }
        glfwSwapBuffers(window);
    }
    return 0;
}

}  // namespace

int run_render_command(const RenderOptions& o) {
    // Every value before any work (cli_numbers.h's ranges): nothing is opened, painted or written
    // for a bad one. --select is checked against the scene once it is made.
    const ImageSize size = parse_image_size(o.size, "--size", o.stereo ? 2 : 1);
    const int w = size.width, h = size.height;
    const CameraValue camera = o.camera.empty() ? CameraValue{} : parse_camera(o.camera, "--camera");
    const BrushValue brush = o.brush.empty() ? BrushValue{} : parse_brush(o.brush, "--brush");
    if (o.selected < -1)
        throw std::invalid_argument("--select: must be -1 (none) or an SVO of the scene, not " +
                                    std::to_string(o.selected));
    // The GL context first: its errors (no EGL, no 4.5 core) are the likeliest and the clearest.
    std::unique_ptr<gl::HeadlessGl> headless;
    std::unique_ptr<gl::WindowGl> window;
    if (o.window)
        window = std::make_unique<gl::WindowGl>(o.stereo ? 2 * w : w, h, "PolyVox — " + o.scene);
    else
        headless = std::make_unique<gl::HeadlessGl>();

    cl::Runtime runtime = cl::Runtime::create(o.cl_device);
    // Built-in scenes paint straight into a Voxel State; stroke scripts and scene files go through
    // the Interchange's Engine, as everywhere else.
    std::unique_ptr<VoxelState> own_state;
    std::unique_ptr<ToolExecuter> executer;
    std::unique_ptr<interchange::Engine> engine;
    const auto t_paint = std::chrono::steady_clock::now();
    render::Scene scene;
    if (o.scene.rfind("builtin:", 0) == 0) {
        own_state = std::make_unique<VoxelState>(runtime);
        executer = std::make_unique<ToolExecuter>(*own_state);
        scene = render::build_builtin_scene(o.scene.substr(8), *own_state, *executer);
    } else {
        engine = load_painting(runtime, o.scene);
        scene = painting_scene(*engine);
    }
    VoxelState& state = own_state ? *own_state : engine->state();
    const double paint_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_paint).count();

    if (o.selected >= 0 && size_t(o.selected) >= scene.svos.size())
        throw std::invalid_argument("--select: the scene has " + svos_text(scene.svos.size()) + ", not " +
                                    std::to_string(o.selected));
    Camera cam{scene.eye, scene.target, scene.fovy};
    if (!o.camera.empty()) {
        cam.eye = camera.eye;
        cam.target = camera.target;
        if (camera.fovy) cam.fovy = *camera.fovy;
    }
    render::FrameDesc frame;
    frame.svos = scene.svos;
    frame.grid = !o.no_grid;
    frame.selected = o.selected;
    frame.output = o.visits ? PV_OUTPUT_VISITS : PV_OUTPUT_SHADED;
    if (!o.brush.empty()) {
        render::BrushPreview p;
        p.position = brush.position;
        p.extent = glm::vec3(brush.diameter);
        if (brush.colour) p.colour = glm::vec4(*brush.colour, 1.0f);
        frame.brushes.push_back(p);
    }

    render::Renderer renderer(state);
    std::cout << "Renderer data path: " << render::to_string(renderer.data_path().path) << " ("
              << renderer.data_path().reason << ")\n";
    if (window) return run_window(renderer, state, frame, cam);

    const std::vector<render::View> views =
        eye_views(cam, w, h, o.stereo, render::clip_planes_for(frame, state, cam.eye));
    gl::OffscreenTarget target(o.stereo ? 2 * w : w, h);
    target.bind();
    const render::UploadStats up = renderer.upload();
    renderer.set_counting(true);
    const auto t0 = std::chrono::steady_clock::now();
    for (const render::View& v : views) renderer.draw(v, frame);
    renderer.end_frame();
    glFinish();
    const double frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const render::TraceCounters counters = renderer.counters();
    gl::write_png_rgba8(o.out, target.width(), target.height(), target.read_rgba(), true);
    std::cout << "Wrote " << o.out << " (" << target.width() << "x" << target.height() << ", "
              << scene.svos.size() << " SVOs, painted in " << paint_ms << " ms, uploaded " << (up.bytes >> 10)
              << " KiB, frame " << frame_ms << " ms on " << headless->gl_renderer() << ", " << counters.rays
              << " rays, " << counters.visits_per_ray() << " nodes per ray)\n";
    return 0;
}

}  // namespace pv::app
