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

# OpenVDB, optional (.vdb export, src/interchange/vdb_export.cpp): found -> the interface target
# polyvox_openvdb, which defines POLYVOX_HAVE_OPENVDB for what links it. Found directly, as
# tests/bench/openvdb.cmake explains: Debian's FindOpenVDB.cmake fails the whole configure without
# Boost.Iostreams and sets BUILD_SHARED_LIBS in the caller's scope. Imath is linked by name (its
# CMake config names Python files Debian does not install). -DPOLYVOX_WITH_OPENVDB=OFF leaves it out.
option(POLYVOX_WITH_OPENVDB "Write .vdb files when OpenVDB is found" ON)
set(POLYVOX_HAVE_OPENVDB OFF)
if(POLYVOX_WITH_OPENVDB)
  find_path(POLYVOX_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
  find_library(POLYVOX_OPENVDB_LIBRARY openvdb)
  find_library(POLYVOX_OPENVDB_IMATH_LIBRARY NAMES Imath-3_1 Imath)
  find_path(POLYVOX_OPENVDB_BOOST_INCLUDE_DIR boost/numeric/conversion/conversion_traits.hpp)
  find_package(TBB CONFIG QUIET)
  if(POLYVOX_OPENVDB_INCLUDE_DIR AND POLYVOX_OPENVDB_LIBRARY AND POLYVOX_OPENVDB_IMATH_LIBRARY
     AND POLYVOX_OPENVDB_BOOST_INCLUDE_DIR AND TARGET TBB::tbb)
    add_library(polyvox_openvdb INTERFACE)
    target_include_directories(polyvox_openvdb SYSTEM INTERFACE ${POLYVOX_OPENVDB_INCLUDE_DIR}
                               ${POLYVOX_OPENVDB_BOOST_INCLUDE_DIR})
    target_link_libraries(polyvox_openvdb INTERFACE ${POLYVOX_OPENVDB_LIBRARY} ${POLYVOX_OPENVDB_IMATH_LIBRARY}
                          TBB::tbb)
    target_compile_definitions(polyvox_openvdb INTERFACE POLYVOX_HAVE_OPENVDB)
    set(POLYVOX_HAVE_OPENVDB ON)
  endif()
endif()
if(POLYVOX_HAVE_OPENVDB)
  message(STATUS "OpenVDB ${POLYVOX_OPENVDB_LIBRARY}: .vdb export enabled")
else()
  message(STATUS "OpenVDB not found (or POLYVOX_WITH_OPENVDB=OFF): .vdb export disabled; "
                 "scripts/setup installs libopenvdb-dev and libboost-dev")
endif()
