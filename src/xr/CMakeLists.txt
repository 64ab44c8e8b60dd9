# polyvox_xr: OpenXR error handling and runtime discovery (design doc 4.3).
add_library(polyvox_xr STATIC xr_check.cpp runtime_probe.cpp)
target_include_directories(polyvox_xr PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(polyvox_xr PUBLIC OpenXR::openxr_loader PRIVATE polyvox_warnings)
