# PolyVox — a VR painting application whose geometry lives in sparse voxel octrees on the GPU.
# The modules mirror the design (docs/design.md): core, cl, voxel_state (4.1), yggdrasil (4.2),
# gl and render, input and xr (4.3), ui (4.4), interchange (4.5) and the app that ties them together.
cmake_minimum_required(VERSION 3.25)
project(PolyVox VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(POLYVOX_BUILD_TESTS "Build the tests" ON)
option(POLYVOX_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Dependencies)

# Kernels and shaders are read and built at run time; the binaries find them in this source tree
# unless POLYVOX_DATA_DIR says otherwise (src/core/data_root.cpp).
set(POLYVOX_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_library(polyvox_warnings INTERFACE)
target_compile_options(polyvox_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion)

add_subdirectory(src)

if(POLYVOX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
