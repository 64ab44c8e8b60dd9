polyvox_add_test(NAME cl_check_test LABEL unit SOURCES cl_check_test.cpp LIBS polyvox_cl)
polyvox_add_test(NAME files_test LABEL unit SOURCES files_test.cpp LIBS polyvox_core)
polyvox_add_test(NAME key_hold_test LABEL unit SOURCES key_hold_test.cpp LIBS polyvox_input)
polyvox_add_test(NAME device_choice_test LABEL unit SOURCES device_choice_test.cpp LIBS polyvox_cl)
polyvox_add_test(NAME validator_test LABEL unit SOURCES validator_test.cpp LIBS polyvox_voxel_state)
polyvox_add_test(NAME swept_tip_test LABEL unit SOURCES swept_tip_test.cpp LIBS polyvox_stroke)
polyvox_add_test(NAME surface_test LABEL unit SOURCES surface_test.cpp LIBS polyvox_stroke)
polyvox_add_test(NAME reference_tools_test LABEL unit SOURCES reference_tools_test.cpp LIBS polyvox_reference)
polyvox_add_test(NAME tool_header_test LABEL unit SOURCES tool_header_test.cpp LIBS polyvox_stroke)
polyvox_add_test(NAME leaf_voxels_test LABEL unit SOURCES leaf_voxels_test.cpp LIBS polyvox_voxel_state)
polyvox_add_test(NAME surface_voxels_test LABEL unit SOURCES surface_voxels_test.cpp LIBS polyvox_scene)
polyvox_add_test(NAME memory_report_test LABEL unit SOURCES memory_report_test.cpp LIBS polyvox_tool_executer)
polyvox_add_test(NAME controls_test LABEL unit SOURCES controls_test.cpp LIBS polyvox_interchange)
polyvox_add_test(NAME navigation_test LABEL unit SOURCES navigation_test.cpp LIBS polyvox_interchange)
polyvox_add_test(NAME ui_menu_test LABEL unit SOURCES ui_menu_test.cpp LIBS polyvox_ui)
polyvox_add_test(NAME quick_controls_test LABEL unit SOURCES quick_controls_test.cpp LIBS polyvox_ui)
polyvox_add_test(NAME symmetry_test LABEL unit SOURCES symmetry_test.cpp LIBS polyvox_interchange)
polyvox_add_test(NAME ui_placement_test LABEL unit SOURCES ui_placement_test.cpp LIBS polyvox_ui)
polyvox_add_test(NAME ui_settings_test LABEL unit SOURCES ui_settings_test.cpp LIBS polyvox_ui)
polyvox_add_test(NAME scene_file_test LABEL unit SOURCES scene_file_test.cpp LIBS polyvox_scene PkgConfig::XXHASH)
polyvox_add_test(NAME scene_export_test LABEL unit SOURCES scene_export_test.cpp LIBS polyvox_scene assimp::assimp)
polyvox_add_test(NAME mesh_write_test LABEL unit SOURCES mesh_write_test.cpp LIBS polyvox_scene)
# `polyvox export`: src/app/scene_commands.cpp compiled into the test (src/app builds only the binary).
find_package(CLI11 CONFIG REQUIRED)
polyvox_add_test(NAME scene_commands_test LABEL unit SOURCES scene_commands_test.cpp ${PROJECT_SOURCE_DIR}/src/app/scene_commands.cpp
                 LIBS polyvox_scene assimp::assimp CLI11::CLI11)
target_include_directories(scene_commands_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
# `polyvox import`'s options are parsed by src/app/scene_commands.cpp, compiled into the test too.
polyvox_add_test(NAME scene_import_test LABEL unit SOURCES scene_import_test.cpp ${PROJECT_SOURCE_DIR}/src/app/scene_commands.cpp
                 LIBS polyvox_scene CLI11::CLI11 PNG::PNG)
target_include_directories(scene_import_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
polyvox_add_test(NAME mesh_simplify_test LABEL unit SOURCES mesh_simplify_test.cpp LIBS polyvox_scene)
# Voxel exports: .vox read back by a reader written from the spec alone, .vdb by OpenVDB's own API.
polyvox_add_test(NAME vox_export_test LABEL unit SOURCES vox_export_test.cpp vox_reader.cpp LIBS polyvox_scene)
polyvox_add_test(NAME vdb_export_test LABEL unit SOURCES vdb_export_test.cpp LIBS polyvox_scene)
if(POLYVOX_HAVE_OPENVDB)
  target_link_libraries(vdb_export_test PRIVATE polyvox_openvdb)
endif()
# Stroke scripts, input timelines and command-line numbers read from hostile input (issue 15).
polyvox_add_test(NAME replay_reader_test LABEL unit SOURCES replay_reader_test.cpp LIBS polyvox_interchange)
polyvox_add_test(NAME input_timeline_reader_test LABEL unit SOURCES input_timeline_reader_test.cpp LIBS polyvox_input)
polyvox_add_test(NAME cli_numbers_test LABEL unit SOURCES cli_numbers_test.cpp ${PROJECT_SOURCE_DIR}/src/app/cli_numbers.cpp
                 LIBS polyvox_core)
target_include_directories(cli_numbers_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
# The desktop window's camera, cursor brush and shortcut table (pure: no window, no GPU).
polyvox_add_test(NAME orbit_camera_test LABEL unit SOURCES orbit_camera_test.cpp LIBS polyvox_input)
polyvox_add_test(NAME cursor_brush_test LABEL unit SOURCES cursor_brush_test.cpp LIBS polyvox_input)
polyvox_add_test(NAME desktop_shortcuts_test LABEL unit SOURCES desktop_shortcuts_test.cpp LIBS polyvox_input glfw)
polyvox_add_test(NAME mesh_voxeliser_test LABEL unit SOURCES mesh_voxeliser_test.cpp LIBS polyvox_scene)
# `polyvox import --fill` and the open-mesh warning, through src/app/scene_commands.cpp.
polyvox_add_test(NAME mesh_import_fill_cli_test LABEL unit SOURCES mesh_import_fill_cli_test.cpp
                 ${PROJECT_SOURCE_DIR}/src/app/scene_commands.cpp LIBS polyvox_scene CLI11::CLI11)
target_include_directories(mesh_import_fill_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
polyvox_add_test(NAME mesh_import_hostile_test LABEL unit SOURCES mesh_import_hostile_test.cpp LIBS polyvox_scene)
