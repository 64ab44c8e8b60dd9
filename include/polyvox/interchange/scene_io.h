// scene_io.h — scene files and the running Engine: capture the painting as SceneData, and open a
// SceneData into the Engine, replacing the whole Voxel State (docs/scene-format.md).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/scene_file.h"

namespace pv::interchange {

// The engine's painting: every layer (table order) with its SVO compacted, the selected layer,
// the brush, and `palette` (the UI's recent colours, which the engine does not hold).
SceneData capture_scene(Engine& engine, std::vector<glm::vec4> palette = {});

// Replaces the engine's painting with `scene`: a new Voxel State (the layers' nodes packed from
// node 0, every other node threaded into balanced free lists by the device's heap initialisation),
// grown first when the scene needs more nodes than the Data Buffer holds; each SVO's depth; the
// layer table (ids kept), the selection and the brush. Everything is checked (check_scene) before
// anything is touched: on a SceneFileError the painting is unchanged (a growth may already have
// happened; it adds free nodes only). Undo history is the caller's.
void open_scene_into(Engine& engine, const SceneData& scene);

// capture_scene + save_scene; load_scene + open_scene_into (without a second check_scene: the
// reader's last step is the same check on the same data).
void save_engine_scene(Engine& engine, const std::string& path, std::vector<glm::vec4> palette = {});
SceneData open_scene_file(Engine& engine, const std::string& path);

// The Voxel State open_scene_into leaves, built on the host, for a Data Buffer of `capacity` nodes
// (at least scene.total_nodes()), `heap_sets` sets and `max_svos` slots; layer i takes slot i. The
// open itself never builds it (VoxelState::restore_packed): it is the tests' oracle.
VoxelStateSnapshot scene_snapshot(const SceneData& scene, uint32_t capacity, uint32_t heap_sets,
                                  uint32_t max_svos);

}  // namespace pv::interchange
