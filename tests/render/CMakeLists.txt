include(PolyvoxTestFallback)

# Needs a GL 4.5 context (Mesa llvmpipe is enough); fails, never skips, when none can be made.
polyvox_add_test(NAME render_gl_tests LABEL render
  SOURCES headless_gl_test.cpp gl_compute_test.cpp imgui_gl_test.cpp
  LIBS polyvox_gl polyvox_imgui)

polyvox_add_test(NAME render_png_tests LABEL render
  SOURCES png_test.cpp
  LIBS polyvox_gl)

polyvox_add_test(NAME render_link_tests LABEL render
  SOURCES link_smoke_test.cpp
  LIBS polyvox_gl glm::glm)
