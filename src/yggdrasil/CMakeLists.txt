# The OpenCL runtime layer Yggdrasil's programs run on (device choice, checked calls, programs).
add_library(polyvox_cl_runtime STATIC cl_check.cpp cl_device.cpp cl_runtime.cpp)
target_include_directories(polyvox_cl_runtime PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(polyvox_cl_runtime PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
target_link_libraries(polyvox_cl_runtime PUBLIC polyvox_opencl PRIVATE polyvox_warnings)
