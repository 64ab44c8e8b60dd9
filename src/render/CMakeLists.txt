# polyvox_gl: headless OpenGL 4.5 context (EGL, no X server) and PNG output (design doc 4.3).
add_library(polyvox_gl STATIC headless_gl.cpp png_writer.cpp)
target_include_directories(polyvox_gl PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(polyvox_gl
  PUBLIC polyvox_glad OpenGL::EGL OpenGL::OpenGL glfw PNG::PNG
  PRIVATE polyvox_warnings)

# polyvox_renderer: the Renderer (design doc 4.2.5). Shaders are read at run time from
# shaders/ under pv::cl::data_root(), the same folder the kernels are found in.
add_library(polyvox_renderer STATIC
  gl_check.cpp shader_program.cpp view.cpp svo_draw.cpp node_mirror.cpp offscreen_target.cpp renderer.cpp
  reference_tracer.cpp window_gl.cpp)
target_link_libraries(polyvox_renderer PUBLIC polyvox_gl polyvox_voxel_state glm::glm PRIVATE polyvox_warnings)

# Built-in scenes and stroke scripts (painted with the Tool Executer): `polyvox render`, tests, bench.
add_library(polyvox_render_scenes STATIC builtin_scenes.cpp)
target_link_libraries(polyvox_render_scenes
  PUBLIC polyvox_renderer polyvox_tool_executer PRIVATE polyvox_warnings)
