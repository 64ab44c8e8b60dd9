# polyvox_gl: OpenGL 4.5 core contexts (headless EGL, or a GLFW window), checked calls
# (PV_CHECK_GL), handles, shader programs, framebuffers for eyes and off-screen images, PNG files.
add_library(polyvox_gl STATIC
  gl_check.cpp shader_program.cpp headless_gl.cpp window_gl.cpp offscreen_target.cpp eye_target.cpp png_writer.cpp
  saved_draw_state.cpp)
target_link_libraries(polyvox_gl
  PUBLIC polyvox_core polyvox_glad OpenGL::EGL OpenGL::OpenGL glfw PNG::PNG
  PRIVATE polyvox_warnings)
