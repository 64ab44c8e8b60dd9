find_package(CLI11 CONFIG REQUIRED)  # command-line parsing, Debian libcli11-dev

add_executable(polyvox main.cpp device_report.cpp render_command.cpp xr_command.cpp script_replay.cpp)
target_compile_definitions(polyvox PRIVATE POLYVOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(polyvox PRIVATE polyvox_interchange polyvox_voxel_state polyvox_xr polyvox_xr_session polyvox_render_scenes CLI11::CLI11 polyvox_warnings)
