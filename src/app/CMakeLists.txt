find_package(CLI11 CONFIG REQUIRED)  # command-line parsing, Debian libcli11-dev

# The painting session every mode runs (Interchange + menu + renderer), as a library so that the
# render tests drive it headless.
add_library(polyvox_session STATIC painting_session.cpp cli_numbers.cpp)
target_include_directories(polyvox_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyvox_session PUBLIC polyvox_interchange polyvox_scene polyvox_ui_gl polyvox_renderer
                                      PRIVATE polyvox_warnings)

add_executable(polyvox main.cpp device_report.cpp render_command.cpp xr_command.cpp script_replay.cpp scene_commands.cpp)
target_compile_definitions(polyvox PRIVATE POLYVOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(polyvox PRIVATE polyvox_session polyvox_voxel_state polyvox_xr polyvox_xr_session
                                      polyvox_render_scenes CLI11::CLI11 polyvox_warnings)
