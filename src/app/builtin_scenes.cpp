#include "builtin_scenes.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

namespace pv::render {
namespace {

using glm::vec3;

// The corner position that puts the SVO's centre at `centre` in the world.
SvoInstance place(SvoId svo, uint32_t depth, vec3 centre, glm::quat q, float voxel_size) {
    const float half = 0.5f * float(1u << depth) * voxel_size;
    return {svo, centre - q * vec3(half), q, voxel_size};
}

pv_stroke stroke(vec3 p0, vec3 p1, vec3 extent, glm::vec4 colour, uint32_t shape = PV_TIP_ELLIPSOID) {
    pv_stroke s = make_stroke(p0.x, p0.y, p0.z, p1.x, p1.y, p1.z, 1.0f);
    for (int k = 0; k < 3; ++k) s.extent[k] = extent[k];
    for (int k = 0; k < 4; ++k) s.colour[k] = colour[k];
    s.shape = shape;
    return s;
}

pv_stroke dab(vec3 p, float diameter, glm::vec4 colour) { return stroke(p, p, vec3(diameter), colour); }
pv_stroke box(vec3 p, vec3 extent, glm::vec4 colour) { return stroke(p, p, extent, colour, PV_TIP_BOX); }

glm::quat about(vec3 axis, float degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// Paints one segment as the Interchange's retry loop would: a segment that runs out of nodes
// (rolled back whole) grows the Data Buffer to twice its size and runs again. Without this a
// scene would silently lose its last strokes, and which ones would depend on the device's
// number of heap sets: a different painting on another machine.
class ScenePainter {
public:
    ScenePainter(VoxelState& state, ToolExecuter& executer) : state_(state), executer_(executer) {}

    void apply(SvoId svo, const std::string& tool, const pv_stroke& stroke) {
        for (;;) {
            const StrokeStats stats = executer_.apply(svo, tool, stroke);
            if (stats.status != SegmentStatus::kNeedMemory) return;
            const uint64_t doubled = 2ull * state_.capacity();
            if (doubled > UINT32_MAX) throw std::runtime_error("a built-in scene needs more than 2^32 nodes");
            state_.grow(uint32_t(doubled));  // throws when the device cannot hold it
        }
    }

private:
    VoxelState& state_;
    ToolExecuter& executer_;
};

}  // namespace

std::vector<std::string> builtin_scene_names() { return {"voxel", "sphere", "room", "pair", "painted"}; }

Scene build_builtin_scene(const std::string& name, VoxelState& state, ToolExecuter& executer) {
    Scene scene;
    ScenePainter ex(state, executer);
    const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
    if (name == "voxel") {
        const SvoId svo = state.create_svo(4);
        ex.apply(svo, "add", dab({8.5f, 8.5f, 8.5f}, 1.0f, {0.95f, 0.8f, 0.2f, 1.0f}));
        scene.svos.push_back(place(svo, 4, {0.0f, 1.0f, 0.0f}, identity, 0.05f));
        scene.eye = {0.12f, 1.1f, 0.2f};
        scene.target = {0.0f, 1.0f, 0.0f};
        scene.fovy = 0.5f;
    } else if (name == "sphere") {
        const SvoId svo = state.create_svo(7);
        ex.apply(svo, "add", dab({64.0f, 64.0f, 64.0f}, 90.0f, {0.9f, 0.45f, 0.2f, 1.0f}));
        scene.svos.push_back(place(svo, 7, {0.0f, 1.0f, 0.0f}, identity, 0.01f));
        scene.eye = {0.8f, 1.35f, 1.3f};
        scene.target = {0.0f, 1.0f, 0.0f};
        scene.fovy = 0.8f;
    } else if (name == "room") {
        // Walls six voxels thick around a 48-voxel hollow; the eye stands inside it.
        const SvoId svo = state.create_svo(6);
        ex.apply(svo, "add", box({32.0f, 32.0f, 32.0f}, vec3(60.0f), {0.75f, 0.72f, 0.66f, 1.0f}));
        ex.apply(svo, "remove", box({32.0f, 32.0f, 32.0f}, vec3(48.0f), {1.0f, 1.0f, 1.0f, 1.0f}));
        ex.apply(svo, "add", dab({24.0f, 14.0f, 22.0f}, 12.0f, {0.2f, 0.4f, 0.9f, 1.0f}));
        ex.apply(svo, "add", box({42.0f, 16.0f, 20.0f}, {6.0f, 16.0f, 6.0f}, {0.3f, 0.8f, 0.35f, 1.0f}));
        scene.svos.push_back(place(svo, 6, {0.0f, 1.6f, 0.0f}, identity, 0.05f));
        scene.eye = {0.1f, 1.5f, 0.9f};
        scene.target = {-0.2f, 1.0f, -1.0f};
        scene.fovy = 1.4f;
    } else if (name == "pair") {
        const SvoId a = state.create_svo(6);
        ex.apply(a, "add", dab({32.0f, 32.0f, 32.0f}, 50.0f, {0.3f, 0.85f, 0.4f, 1.0f}));
        const SvoId b = state.create_svo(7);
        ex.apply(b, "add", box({64.0f, 64.0f, 64.0f}, {90.0f, 50.0f, 64.0f}, {0.6f, 0.35f, 0.85f, 1.0f}));
        scene.svos.push_back(place(a, 6, {-0.25f, 1.0f, 0.0f}, about({0, 1, 0}, 30.0f), 0.02f));
        scene.svos.push_back(place(b, 7, {0.25f, 1.05f, 0.15f}, about({1, 0, 1}, 40.0f), 0.007f));
        scene.eye = {0.1f, 1.4f, 1.9f};
        scene.target = {0.0f, 1.0f, 0.0f};
        scene.fovy = 0.8f;
    } else if (name == "painted") {
        const SvoId svo = state.create_svo(9);
        ex.apply(svo, "add", box({256, 32, 256}, {384, 32, 384}, {0.55f, 0.55f, 0.58f, 1.0f}));
        ex.apply(svo, "add", dab({180, 110, 200}, 120, {0.85f, 0.25f, 0.2f, 1.0f}));
        ex.apply(svo, "add", dab({330, 100, 300}, 100, {0.2f, 0.4f, 0.85f, 1.0f}));
        ex.apply(svo, "add", stroke({120, 60, 380}, {400, 200, 140}, vec3(36), {0.95f, 0.8f, 0.2f, 1.0f}));
        pv_stroke tilted = box({300, 150, 150}, {80, 60, 80}, {0.3f, 0.75f, 0.35f, 1.0f});
        const glm::quat q = about({1, 1, 0}, 30.0f);
        tilted.orientation = to_pv_quat(q);
        ex.apply(svo, "add", tilted);
        ex.apply(svo, "remove", dab({215, 150, 235}, 50, {1, 1, 1, 1}));
        ex.apply(svo, "paint",
                 stroke({120, 140, 180}, {240, 140, 180}, vec3(30), {0.95f, 0.95f, 0.9f, 1.0f}));
        scene.svos.push_back(place(svo, 9, {0.0f, 1.024f, 0.0f}, identity, 0.004f));
        scene.eye = {1.4f, 1.5f, 2.0f};
        scene.target = {0.0f, 0.5f, 0.0f};
        scene.fovy = 0.9f;
    } else {
        std::string names;
        for (const std::string& n : builtin_scene_names()) names += " " + n;
        throw std::invalid_argument("unknown built-in scene \"" + name + "\"; there are:" + names);
    }
    return scene;
}

Scene load_scene(const std::string& spec, VoxelState& state, ToolExecuter& ex) {
    if (spec.rfind("builtin:", 0) != 0)
        throw std::invalid_argument("\"" + spec +
                                    "\" is not builtin:NAME (stroke scripts and scene files go through "
                                    "the Interchange: polyvox render --scene FILE)");
    return build_builtin_scene(spec.substr(8), state, ex);
}

}  // namespace pv::render
