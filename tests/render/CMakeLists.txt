# Needs a GL 4.5 context (Mesa llvmpipe is enough); fails, never skips, when none can be made.
polyvox_add_test(NAME render_gl_tests LABEL render
  SOURCES headless_gl_test.cpp gl_compute_test.cpp imgui_gl_test.cpp
  LIBS polyvox_gl polyvox_imgui)

polyvox_add_test(NAME render_png_tests LABEL render
  SOURCES png_test.cpp png_output_test.cpp
  LIBS polyvox_gl)

polyvox_add_test(NAME render_link_tests LABEL render
  SOURCES link_smoke_test.cpp
  LIBS polyvox_gl glm::glm)

# The Renderer against its CPU reference, the LOD counter, the data path and the shaders' C twins.
# Scenes are painted with the Tool Executer, so these need PoCL as well as llvmpipe.
polyvox_add_test(NAME render_renderer_tests LABEL render
  SOURCES render_fixture.cpp render_compare_test.cpp lod_test.cpp upload_test.cpp overlay_test.cpp clip_planes_test.cpp
          adaptive_resolution_test.cpp
  LIBS polyvox_app_scenes polyvox_test_support)

polyvox_add_test(NAME render_shader_tests LABEL render
  SOURCES shader_test.cpp
  LIBS polyvox_renderer)

# Plain C++ parts of the renderer: the proxy geometry and the adaptive-resolution controller.
polyvox_add_test(NAME render_geometry_tests LABEL render
  SOURCES proxy_geometry_test.cpp resolution_scale_test.cpp
  LIBS polyvox_renderer)

# `polyvox render` end to end: a built-in scene into a PNG; bad input is a clear error.
add_test(NAME polyvox_render_png
  COMMAND polyvox render --scene builtin:sphere --size 64x48 --select 0 --brush 0.3,1.2,0.5,0.1
          --out ${CMAKE_CURRENT_BINARY_DIR}/polyvox_render_sphere.png)
set_tests_properties(polyvox_render_png PROPERTIES LABELS render
  ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}"
  PASS_REGULAR_EXPRESSION "Renderer data path: copy of changed node ranges.*Wrote .*polyvox_render_sphere.png \\(64x48")
add_test(NAME polyvox_render_unknown_scene COMMAND polyvox render --scene builtin:nope --out unused.png)
set_tests_properties(polyvox_render_unknown_scene PROPERTIES LABELS render
  ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}"
  PASS_REGULAR_EXPRESSION "unknown built-in scene \"nope\"; there are: voxel sphere room pair painted")
# A stroke script goes through the Interchange (the same format as `polyvox replay`).
add_test(NAME polyvox_render_stroke_script
  COMMAND polyvox render --scene ${PROJECT_SOURCE_DIR}/assets/strokes/sphere.json --size 64x48
          --out ${CMAKE_CURRENT_BINARY_DIR}/polyvox_render_script.png)
set_tests_properties(polyvox_render_stroke_script PROPERTIES LABELS render
  ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}"
  PASS_REGULAR_EXPRESSION "Wrote .*polyvox_render_script.png \\(64x48, 1 SVOs")
add_test(NAME polyvox_render_bad_size COMMAND polyvox render --size 64by48)
set_tests_properties(polyvox_render_bad_size PROPERTIES LABELS render
  PASS_REGULAR_EXPRESSION "--size: must be WxH")

# The world-space menu (issue 7): its ImGui texture, laser clicks, the desktop path, and the panel
# quad's depth against painted SVOs (PoCL paints the scene, llvmpipe draws it); the quad against an
# analytic projection and the drawn laser beam (issue 18).
polyvox_add_test(NAME render_ui_panel_tests LABEL render
  SOURCES ui_panel_test.cpp ui_panel_projection_test.cpp ui_laser_beam_test.cpp render_fixture.cpp
  LIBS polyvox_ui_gl polyvox_app_scenes polyvox_test_support)

# The Interchange's frame end to end (input to image), headless.
polyvox_add_test(NAME render_interchange_tests LABEL render
  SOURCES interchange_frame_test.cpp
  LIBS polyvox_interchange polyvox_renderer polyvox_test_support)

# The painting session every mode runs: strokes, undo, save and recovery, headless.
polyvox_add_test(NAME render_session_tests LABEL render
  SOURCES painting_session_test.cpp
  LIBS polyvox_session polyvox_test_support)

# No headset, no display: the bare binary runs the headless demo and writes demo.png.
polyvox_add_test(NAME render_headless_demo_tests LABEL render
  SOURCES headless_demo_test.cpp
  LIBS polyvox_gl)
target_compile_definitions(render_headless_demo_tests PRIVATE POLYVOX_BINARY="$<TARGET_FILE:polyvox>")
add_dependencies(render_headless_demo_tests polyvox)
