# polyvox_cl: the OpenCL runtime every device module runs on — device choice, checked calls
# (PV_CHECK_CL), handles, the context, queue and program cache.
add_library(polyvox_cl STATIC cl_check.cpp cl_device.cpp cl_runtime.cpp)
target_link_libraries(polyvox_cl PUBLIC polyvox_core polyvox_opencl PRIVATE polyvox_warnings)
