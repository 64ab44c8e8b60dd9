#include "polyvox/render/builtin_scenes.h"

#include <fstream>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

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

glm::quat about(vec3 axis, float degrees) { return glm::angleAxis(glm::radians(degrees), glm::normalize(axis)); }

vec3 vec3_of(const nlohmann::json& j, const char* what) {
    if (!j.is_array() || j.size() != 3) throw std::invalid_argument(std::string(what) + " must be [x, y, z]");
    return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

}  // namespace

std::vector<std::string> builtin_scene_names() { return {"voxel", "sphere", "room", "pair", "painted"}; }

Scene build_builtin_scene(const std::string& name, VoxelState& state, ToolExecuter& ex) {
    Scene scene;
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
        tilted.orientation[0] = q.x, tilted.orientation[1] = q.y, tilted.orientation[2] = q.z, tilted.orientation[3] = q.w;
        ex.apply(svo, "add", tilted);
        ex.apply(svo, "remove", dab({215, 150, 235}, 50, {1, 1, 1, 1}));
        ex.apply(svo, "paint", stroke({120, 140, 180}, {240, 140, 180}, vec3(30), {0.95f, 0.95f, 0.9f, 1.0f}));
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

Scene load_stroke_script(const std::string& path, VoxelState& state, ToolExecuter& ex) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("cannot read stroke script " + path);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(path + ": " + e.what());
    }
    Scene scene;
    try {
        for (const auto& j : doc.at("svos")) {
            const uint32_t depth = j.value("depth", uint32_t(PV_DEFAULT_DEPTH));
            const SvoId svo = state.create_svo(depth);
            glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
            if (j.contains("rotation"))
                q = about(vec3_of(j["rotation"].at("axis"), "rotation.axis"), j["rotation"].at("degrees").get<float>());
            const float voxel = j.value("voxel_size", 0.01f);
            const vec3 centre = j.contains("centre") ? vec3_of(j["centre"], "centre") : vec3(0.0f, 1.0f, 0.0f);
            for (const auto& s : j.value("strokes", nlohmann::json::array())) {
                const vec3 p0 = vec3_of(s.at("from"), "from");
                const vec3 p1 = s.contains("to") ? vec3_of(s["to"], "to") : p0;
                const vec3 extent = s.contains("extent") ? vec3_of(s["extent"], "extent")
                                                         : vec3(s.value("diameter", 8.0f));
                std::vector<float> c = s.value("colour", std::vector<float>{1, 1, 1, 1});
                c.resize(4, 1.0f);
                const std::string shape = s.value("shape", std::string("ellipsoid"));
                if (shape != "ellipsoid" && shape != "box")
                    throw std::invalid_argument("shape must be \"ellipsoid\" or \"box\", not \"" + shape + "\"");
                pv_stroke st = stroke(p0, p1, extent, {c[0], c[1], c[2], c[3]},
                                      shape == "box" ? PV_TIP_BOX : PV_TIP_ELLIPSOID);
                st.weight = s.value("weight", 1.0f);
                ex.apply(svo, s.value("tool", std::string("add")), st);
            }
            scene.svos.push_back(place(svo, depth, centre, q, voxel));
        }
        if (doc.contains("camera")) {
            const auto& c = doc["camera"];
            if (c.contains("eye")) scene.eye = vec3_of(c["eye"], "camera.eye");
            if (c.contains("target")) scene.target = vec3_of(c["target"], "camera.target");
            if (c.contains("fov_degrees")) scene.fovy = glm::radians(c["fov_degrees"].get<float>());
        }
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(path + ": " + e.what());
    }
    return scene;
}

Scene load_scene(const std::string& spec, VoxelState& state, ToolExecuter& ex) {
    if (spec.rfind("builtin:", 0) == 0) return build_builtin_scene(spec.substr(8), state, ex);
    return load_stroke_script(spec, state, ex);
}

}  // namespace pv::render
