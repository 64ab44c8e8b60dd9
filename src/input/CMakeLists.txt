# polyvox_input: the one input struct (InputFrame) and what makes and reads it without OpenXR —
# per-hand button mapping, scripted timelines and input logs, the headset simulator, and the desktop
# window's pure parts (orbit camera, the tip under the cursor, the shortcut table, key holds).
add_library(polyvox_input STATIC input_mapping.cpp input_script.cpp desktop_simulator.cpp orbit_camera.cpp
  cursor_brush.cpp desktop_shortcuts.cpp key_hold.cpp)
# Compiled alone (not in a unity batch): tests/fuzz compiles input_script.cpp again with the fuzzing flags and
# links this library too, which must then hold input_script.cpp as a member of its own.
set_source_files_properties(input_script.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(polyvox_input PUBLIC polyvox_core glm::glm
  PRIVATE nlohmann_json::nlohmann_json polyvox_warnings)
