# polyvox_gl: headless OpenGL 4.5 context (EGL, no X server) and PNG output (design doc 4.3).
add_library(polyvox_gl STATIC headless_gl.cpp png_writer.cpp)
target_include_directories(polyvox_gl PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(polyvox_gl
  PUBLIC polyvox_glad OpenGL::EGL OpenGL::OpenGL glfw PNG::PNG
  PRIVATE polyvox_warnings)
