// builtin_scenes.h — scenes painted with the Tool Executer, for `polyvox render`, the render
// tests and the benchmark, by name. (Stroke scripts and scene files are the Interchange's:
// docs/replay.md, docs/scene-format.md.)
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

// "builtin:NAME"; anything else, an unknown name or a bad field throws std::invalid_argument.
Scene load_scene(const std::string& spec, VoxelState& state, ToolExecuter& executer);

// Paints the whole scene: a segment that runs out of nodes grows the state (doubling its
// capacity) and runs again, so every machine paints the same scene.
Scene build_builtin_scene(const std::string& name, VoxelState& state, ToolExecuter& executer);

}  // namespace pv::render
