# Tests, one folder per kind, each labelled for ctest -L: unit (host only), kernels (OpenCL on
# PoCL), render (OpenGL on llvmpipe), xr, desktop (the desktop window under Xvfb, driven by xdotool).
# Device tests fail, never skip, when the device is missing.

# One PoCL kernel cache for every preset and for scripts/test (which sets the same folder).
set(POLYVOX_POCL_CACHE "${PROJECT_SOURCE_DIR}/build/pocl-cache")

# Every test program labelled unit, so the sanitizer pass (.ci/run) builds only what it runs.
add_custom_target(polyvox_unit_tests)

# polyvox_add_test(NAME n LABEL l SOURCES s... LIBS t...)
# GoogleTest's header takes longer to compile than most tests do: it (with GLM and the standard
# headers every test uses) is precompiled once, here, and every test program reuses it.
add_library(polyvox_test_pch STATIC support/test_pch.cpp)
target_link_libraries(polyvox_test_pch PRIVATE GTest::gtest glm::glm polyvox_warnings)
target_compile_definitions(polyvox_test_pch PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
target_precompile_headers(polyvox_test_pch PRIVATE
  <gtest/gtest.h> <glm/glm.hpp> <glm/gtc/quaternion.hpp>
  <algorithm> <cmath> <cstdint> <functional> <map> <memory> <optional> <string> <vector>)

function(polyvox_add_test)
  cmake_parse_arguments(ARG "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main polyvox_warnings)
  target_compile_definitions(${ARG_NAME} PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
  target_precompile_headers(${ARG_NAME} REUSE_FROM polyvox_test_pch)
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS ${ARG_LABEL}
                       ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}")
  if(ARG_LABEL STREQUAL "unit")
    add_dependencies(polyvox_unit_tests ${ARG_NAME})
  endif()
endfunction()

add_library(polyvox_test_support STATIC support/test_runtime.cpp support/test_heaps.cpp)
target_include_directories(polyvox_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(polyvox_test_support PRIVATE POLYVOX_SOURCE_DIR="${POLYVOX_SOURCE_DIR}")
target_link_libraries(polyvox_test_support PUBLIC polyvox_voxel_state GTest::gtest)

add_subdirectory(unit)
add_subdirectory(kernels)
add_subdirectory(render)
add_subdirectory(xr)
add_subdirectory(crash)
add_subdirectory(hostile)
add_subdirectory(layering)
add_subdirectory(desktop)
if(POLYVOX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")  # libFuzzer targets (label fuzz); gcc builds skip them
  add_subdirectory(fuzz)
endif()

# `polyvox --info` (what scripts/run shows): the device report names the choice, the heap sets and
# the OpenXR answer; with no runtime that answer is a normal line, not a crash.
add_test(NAME polyvox_info COMMAND polyvox --info)
set_tests_properties(polyvox_info PROPERTIES LABELS kernels
  ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE};XR_RUNTIME_JSON=${CMAKE_BINARY_DIR}/no-such-runtime.json"
  PASS_REGULAR_EXPRESSION "Chosen: .*because.*Heap sets: [0-9]+.*OpenXR runtime: none \\(xrCreateInstance returned XR_ERROR")
add_test(NAME polyvox_info_unknown_device COMMAND polyvox --info --cl-device no-such-device)
set_tests_properties(polyvox_info_unknown_device PROPERTIES LABELS kernels WILL_FAIL TRUE
  ENVIRONMENT "XR_RUNTIME_JSON=${CMAKE_BINARY_DIR}/no-such-runtime.json")
