# polyvox_xr: the OpenXR layer (design 4.3), the only module that links the OpenXR loader —
# checked calls, the runtime probe, bindings, pose conversion, the session state machine, and
# the session itself on a GLX context from GLFW.
add_library(polyvox_xr STATIC
  xr_check.cpp runtime_probe.cpp bindings.cpp xr_math.cpp session_state.cpp xr_session.cpp)
target_link_libraries(polyvox_xr PUBLIC polyvox_input OpenXR::openxr_loader glm::glm
  PRIVATE glfw OpenGL::GLX X11::X11 nlohmann_json::nlohmann_json polyvox_warnings)
