find_package(CLI11 CONFIG REQUIRED)  # command-line parsing, Debian libcli11-dev

# Built-in scenes for `polyvox render`, the render tests and the renderer benchmark.
add_library(polyvox_app_scenes STATIC builtin_scenes.cpp)
target_include_directories(polyvox_app_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyvox_app_scenes PUBLIC polyvox_renderer polyvox_tool_executer PRIVATE polyvox_warnings)

# `polyvox export` and `polyvox import` and the command line's number checks, as a library: the
# binary and the tests of those commands link the one compiled copy (CLI11 is a slow header).
add_library(polyvox_scene_commands STATIC scene_commands.cpp cli_numbers.cpp)
target_include_directories(polyvox_scene_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyvox_scene_commands PUBLIC polyvox_scene CLI11::CLI11 PRIVATE polyvox_warnings)

add_executable(polyvox
  main.cpp command_line.cpp device_report.cpp render_command.cpp session_modes.cpp xr_mode.cpp desktop_mode.cpp simulate_xr_mode.cpp desktop_events.cpp replay_command.cpp frame_sources.cpp script_replay.cpp stop_signals.cpp start_clock.cpp)
target_compile_definitions(polyvox PRIVATE POLYVOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(polyvox PRIVATE polyvox_session polyvox_app_scenes polyvox_scene_commands polyvox_xr CLI11::CLI11
  polyvox_warnings)
