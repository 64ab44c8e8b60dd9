# polyvox_input: the one input struct (InputFrame) and what makes and reads it without OpenXR —
# per-hand button mapping, scripted timelines and input logs, the headset simulator, and the desktop
# window's pure parts (orbit camera, the tip under the cursor, the shortcut table, key holds).
add_library(polyvox_input STATIC input_mapping.cpp input_script.cpp desktop_simulator.cpp orbit_camera.cpp
  cursor_brush.cpp desktop_shortcuts.cpp key_hold.cpp)
target_link_libraries(polyvox_input PUBLIC polyvox_core glm::glm
  PRIVATE nlohmann_json::nlohmann_json polyvox_warnings)
