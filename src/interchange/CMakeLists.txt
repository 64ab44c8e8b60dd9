# The Interchange (design 4.5): the main loop between OpenXR, the UI and Yggdrasil: commands as
# plain data, the pure control function, layers, the engine that runs commands, the memory retry
# loop, and replay of scripts.
add_library(polyvox_interchange STATIC paint_segment.cpp layer.cpp commands.cpp controls.cpp engine.cpp history.cpp replay.cpp main_loop.cpp)
target_link_libraries(polyvox_interchange PUBLIC polyvox_tool_executer polyvox_xr glm::glm nlohmann_json::nlohmann_json
  PRIVATE polyvox_warnings)

# Scene files (.pvox, docs/scene-format.md) and mesh export (docs/export.md). The format code
# (scene_file*.cpp) is host-only; scene_io.cpp opens scenes into the Engine.
add_library(polyvox_scene STATIC scene_file.cpp scene_file_disk.cpp scene_io.cpp mesh_export.cpp mesh_import.cpp)
target_link_libraries(polyvox_scene PUBLIC polyvox_interchange polyvox_voxel_state
  PRIVATE PkgConfig::XXHASH PkgConfig::ZSTD assimp::assimp polyvox_warnings)
