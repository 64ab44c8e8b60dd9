# polyvox_renderer: the Renderer (design 4.2.5). Shaders are read at run time from shaders/
# under pv::data_root(). It reads the Voxel State (the Data Buffer is copied into a GL buffer).
add_library(polyvox_renderer STATIC view.cpp svo_draw.cpp node_mirror.cpp renderer.cpp reference_tracer.cpp
  resolution_scale.cpp frame_timer.cpp)
target_link_libraries(polyvox_renderer PUBLIC polyvox_gl polyvox_voxel_state glm::glm PRIVATE polyvox_warnings)
