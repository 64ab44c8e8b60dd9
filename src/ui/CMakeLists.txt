# polyvox_ui: the menu model, the panel's placement and the settings file (design 4.4). Plain
# C++ with GLM: no GL, no ImGui, so tests/unit drives it directly.
add_library(polyvox_ui STATIC action.cpp menu.cpp placement.cpp settings.cpp sketchbook.cpp quick_controls.cpp)
target_link_libraries(polyvox_ui PUBLIC polyvox_input glm::glm PRIVATE nlohmann_json::nlohmann_json polyvox_warnings)

# polyvox_ui_gl: the Dear ImGui layer that draws the model into a texture and the texture into the
# world (or the menu straight onto the desktop window), and the controller's laser beam.
add_library(polyvox_ui_gl STATIC menu_panel.cpp desktop_interface.cpp laser_beam.cpp)
target_link_libraries(polyvox_ui_gl PUBLIC polyvox_ui polyvox_gl polyvox_imgui PRIVATE polyvox_warnings)
