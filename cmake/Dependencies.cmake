# Every third-party dependency, found from Debian 12's packages (scripts/packages.txt lists them,
# scripts/setup installs them). Each becomes an imported or interface target; nothing is downloaded.

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# OpenCL: ocl-icd loader + Khronos headers; PoCL is the device in tests.
set(CL_TARGET_OPENCL_VERSION 120)
find_package(OpenCL REQUIRED)
add_library(polyvox_opencl INTERFACE)
target_link_libraries(polyvox_opencl INTERFACE OpenCL::OpenCL)
target_compile_definitions(polyvox_opencl INTERFACE CL_TARGET_OPENCL_VERSION=120)

# OpenXR loader (libopenxr-dev ships a CMake config: OpenXR::openxr_loader, OpenXR::headers).
find_package(OpenXR REQUIRED CONFIG)

# GL stack: GLVND's libOpenGL/libEGL/libGLX; Mesa (llvmpipe) is the driver on machines without a GPU.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL GLX)
find_package(X11 REQUIRED)
find_package(glfw3 3.3 REQUIRED CONFIG)

# Debian's glm config defines glm::glm; older packagings only install headers.
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE "${GLM_INCLUDE_DIR}")
endif()

find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED CONFIG)

if(POLYVOX_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(POLYVOX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(Glad)
include(ImGui)

# Scene files and export (docs/scene-format.md, docs/export.md): xxHash section checksums, zstd
# section compression, Assimp's glTF/OBJ/PLY writers and readers.
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(assimp 5 REQUIRED CONFIG)
