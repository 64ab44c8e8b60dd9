// builtin_scenes.h — scenes painted with the Tool Executer, for `polyvox render`, the render
// tests and the benchmark: built-in ones by name, or a stroke script (JSON, docs/renderer.md)
// until the scene-file format exists.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/render/view.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::render {

struct Scene {
    std::vector<SvoInstance> svos;
    glm::vec3 eye{0.0f, 1.0f, 2.0f};  // a camera that frames it
    glm::vec3 target{0.0f};
    float fovy = 1.0f;  // radians
};

// voxel, sphere, room (a hollow box, seen from inside), pair (two rotated SVOs of different
// voxel sizes overlapping on screen), painted (the benchmark's reference scene).
std::vector<std::string> builtin_scene_names();

// "builtin:NAME" or the path of a stroke script. Throws std::invalid_argument naming what was
// wrong (unknown name, unreadable file, bad field).
Scene load_scene(const std::string& spec, VoxelState& state, ToolExecuter& executer);

Scene build_builtin_scene(const std::string& name, VoxelState& state, ToolExecuter& executer);
Scene load_stroke_script(const std::string& path, VoxelState& state, ToolExecuter& executer);

}  // namespace pv::render
