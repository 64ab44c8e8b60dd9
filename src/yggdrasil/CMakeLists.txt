# The Tool Executer (design 4.2.4): the template in kernels/tool_executer.cl plus kernels/tools/*.cl.
# The Memory Manager (design 4.2.6) lives beside it: the executer balances before large strokes.
add_library(polyvox_tool_executer STATIC tool_executer.cpp tool_program.cpp memory_manager.cpp memory_report.cpp)
# The ToolPrebuilder (tool_program.h) builds the tools on a thread of its own.
find_package(Threads REQUIRED)
target_link_libraries(polyvox_tool_executer PUBLIC polyvox_voxel_state polyvox_stroke Threads::Threads
                      PRIVATE polyvox_warnings)
# pv::prepare_stroke and pv::make_stroke (tool_executer.h) and the tool-header parser
# (tool_header.h): shared by the Tool Executer and the CPU reference. Host evaluation of the shared geometry headers must round once per operation, as the
# kernels do (shared_c.h), so floating-point contraction is off wherever they are evaluated.
add_library(polyvox_stroke STATIC prepare_stroke.cpp tool_header.cpp)
target_compile_options(polyvox_stroke PRIVATE -ffp-contract=off)
# tool_executer.h includes voxel_state.h and so <CL/cl.h>: the OpenCL headers come along.
target_link_libraries(polyvox_stroke PUBLIC polyvox_cl PRIVATE polyvox_warnings)
# The CPU reference of the built-in tools (reference_tools.h), plain C++ on a hash map of voxels.
add_library(polyvox_reference STATIC reference_tools.cpp)
target_compile_options(polyvox_reference PRIVATE -ffp-contract=off)
target_link_libraries(polyvox_reference PUBLIC polyvox_stroke PRIVATE polyvox_warnings)
