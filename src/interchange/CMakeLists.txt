# The Interchange (design 4.5): commands as plain data, the pure control function, layers, the
# Engine with its memory flag loop, undo history, stroke scripts, the frame loop and the painting
# session every mode runs.
add_library(polyvox_interchange STATIC
  paint_segment.cpp layer.cpp commands.cpp controls.cpp engine.cpp history.cpp replay.cpp main_loop.cpp layer_stroke.cpp
  tool_watcher.cpp navigation.cpp)
# Compiled alone (not in a unity batch): tests/fuzz compiles replay.cpp again with the fuzzing flags and
# links this library too, which must then hold replay.cpp as a member of its own.
set_source_files_properties(replay.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(polyvox_interchange PUBLIC polyvox_tool_executer polyvox_input glm::glm nlohmann_json::nlohmann_json
  PRIVATE polyvox_warnings)

# Scene files (.pvox, docs/scene-format.md) and mesh export/import (docs/export.md). The format
# code (scene_file*.cpp) is host-only; scene_io.cpp opens scenes into the Engine.
add_library(polyvox_scene STATIC scene_file.cpp scene_file_disk.cpp scene_io.cpp mesh_export.cpp mesh_write.cpp mesh_import.cpp
  mesh_import_precheck.cpp mesh_import_voxeliser.cpp layer_blocks.cpp vox_palette.cpp vox_export.cpp vdb_export.cpp)
target_link_libraries(polyvox_scene PUBLIC polyvox_interchange polyvox_voxel_state
  PRIVATE PkgConfig::XXHASH PkgConfig::ZSTD assimp::assimp polyvox_warnings)
# .vdb export when OpenVDB was found (cmake/Dependencies.cmake); only vdb_export.cpp includes it.
if(POLYVOX_HAVE_OPENVDB)
  # Alone: OpenVDB's headers are the slowest of all, and no other file needs them.
  set_source_files_properties(vdb_export.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(polyvox_scene PRIVATE polyvox_openvdb)
endif()
# Import's base-colour textures (stb_image from libstb-dev, compiled for PNG and JPEG alone and
# without our warnings: third-party code) and export's simplification (libmeshoptimizer-dev).
find_package(meshoptimizer CONFIG REQUIRED)
target_sources(polyvox_scene PRIVATE mesh_import_texture.cpp image_decoder.cpp mesh_simplify.cpp)
set_source_files_properties(image_decoder.cpp PROPERTIES COMPILE_OPTIONS "-w" SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(polyvox_scene PRIVATE meshoptimizer::meshoptimizer)

# The painting session (Interchange + menu + renderer) and the one frame loop, as a library so
# that the render tests drive it headless.
add_library(polyvox_session STATIC session.cpp frame_loop.cpp)
target_link_libraries(polyvox_session PUBLIC polyvox_interchange polyvox_scene polyvox_ui_gl polyvox_renderer
  PRIVATE polyvox_warnings)
