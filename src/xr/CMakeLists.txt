# polyvox_xr_core: the OpenXR layer's pure parts (design doc 4.3): checked calls, the runtime probe,
# the input struct and its mapping, bindings, pose conversion, the session state machine, scripted
# input. Needs the OpenXR loader but no GL and no window.
add_library(polyvox_xr STATIC
  xr_check.cpp runtime_probe.cpp input_mapping.cpp bindings.cpp xr_math.cpp session_state.cpp input_script.cpp)
target_include_directories(polyvox_xr PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(polyvox_xr PUBLIC OpenXR::openxr_loader glm::glm
  PRIVATE nlohmann_json::nlohmann_json polyvox_warnings)

# polyvox_xr_session: the OpenXR program on a GLX context from GLFW, and the desktop simulator.
add_library(polyvox_xr_session STATIC xr_session.cpp desktop_simulator.cpp)
target_link_libraries(polyvox_xr_session PUBLIC polyvox_xr glfw
  PRIVATE OpenGL::GLX X11::X11 polyvox_warnings)
