# The OpenCL runtime layer Yggdrasil's programs run on (device choice, checked calls, programs).
add_library(polyvox_cl_runtime STATIC cl_check.cpp cl_device.cpp cl_runtime.cpp)
target_include_directories(polyvox_cl_runtime PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(polyvox_cl_runtime PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
target_link_libraries(polyvox_cl_runtime PUBLIC polyvox_opencl PRIVATE polyvox_warnings)

# The Tool Executer (design 4.2.4): the template in kernels/tool_executer.cl plus kernels/tools/*.cl.
# The Memory Manager (design 4.2.6) lives beside it: the executer balances before large strokes.
add_library(polyvox_tool_executer STATIC tool_executer.cpp memory_manager.cpp memory_report.cpp)
target_link_libraries(polyvox_tool_executer PUBLIC polyvox_voxel_state polyvox_stroke PRIVATE polyvox_warnings)
# pv::prepare_stroke and pv::make_stroke (tool_executer.h): shared by the Tool Executer and the CPU
# reference. Host evaluation of the shared geometry headers must round once per operation, as the
# kernels do (shared_c.h), so floating-point contraction is off wherever they are evaluated.
add_library(polyvox_stroke STATIC prepare_stroke.cpp)
target_include_directories(polyvox_stroke PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(polyvox_stroke PRIVATE -ffp-contract=off)
# tool_executer.h includes voxel_state.h and so <CL/cl.h>: the OpenCL headers come along.
target_link_libraries(polyvox_stroke PUBLIC polyvox_opencl PRIVATE polyvox_warnings)
# The CPU reference of the built-in tools (reference_tools.h), plain C++ on a hash map of voxels.
add_library(polyvox_reference STATIC reference_tools.cpp)
target_include_directories(polyvox_reference PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(polyvox_reference PRIVATE -ffp-contract=off)
target_link_libraries(polyvox_reference PUBLIC polyvox_stroke PRIVATE polyvox_warnings)
