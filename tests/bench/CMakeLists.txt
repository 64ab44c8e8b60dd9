# Google Benchmark binaries; scripts/bench runs every bench_* here and writes docs/benchmarks.md.
function(polyvox_add_bench name)
  add_executable(${name} ${ARGN} bench_context.cpp)
  target_link_libraries(${name} PRIVATE polyvox_tool_executer polyvox_test_support benchmark::benchmark
                                        polyvox_warnings)
  target_compile_definitions(${name} PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
endfunction()

polyvox_add_bench(bench_voxel_state bench_voxel_state.cpp)
polyvox_add_bench(bench_tool_executer bench_tool_executer.cpp)
polyvox_add_bench(bench_memory_manager bench_memory_manager.cpp)
target_link_libraries(bench_tool_executer PRIVATE polyvox_reference)

include(${CMAKE_CURRENT_SOURCE_DIR}/openvdb.cmake OPTIONAL)

# The Renderer on the GL device (llvmpipe headless here): frames, rays, nodes per ray, uploads.
polyvox_add_bench(bench_renderer bench_renderer.cpp)
target_link_libraries(bench_renderer PRIVATE polyvox_app_scenes)
polyvox_add_bench(bench_interchange bench_interchange.cpp)
target_link_libraries(bench_interchange PRIVATE polyvox_interchange polyvox_renderer)
# Start-up: the app's first frame (it runs the polyvox binary) and the first stroke of each tool.
polyvox_add_bench(bench_startup bench_startup.cpp)
target_compile_definitions(bench_startup PRIVATE POLYVOX_BINARY="$<TARGET_FILE:polyvox>")
add_dependencies(bench_startup polyvox)

# Undo and redo of a stroke in a 2^22-node state: the exact device path beside the rebuild.
polyvox_add_bench(bench_history bench_history.cpp)
target_link_libraries(bench_history PRIVATE polyvox_interchange)

# A 60-second painting session (timeline written by painting_timeline.cpp) through PaintingSession:
# frame-time percentiles and the worst frame, split into engine, upload and render.
polyvox_add_bench(bench_painting_session bench_painting_session.cpp painting_timeline.cpp)
target_link_libraries(bench_painting_session PRIVATE polyvox_session)
target_compile_definitions(bench_painting_session PRIVATE POLYVOX_BENCH_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# Scene files and export: save/open time and size per million nodes, export of the demo painting.
polyvox_add_bench(bench_scene_file bench_scene_file.cpp)
target_link_libraries(bench_scene_file PRIVATE polyvox_scene)
