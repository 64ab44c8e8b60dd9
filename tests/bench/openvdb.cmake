# bench_openvdb: OpenVDB as a CPU baseline for brush edits (tests/bench/bench_openvdb.cpp). Included
# from tests/bench/CMakeLists.txt. OpenVDB is a benchmark-only dependency: when any part of it is
# missing this prints why and adds nothing, so the main build never depends on it.
#
# Debian 12: apt-get install libopenvdb-dev libboost-dev
#   libopenvdb-dev  headers + libopenvdb.so; pulls in libtbb-dev (TBB's CMake config), libimath-dev
#                   (Imath/half.h, included by openvdb/Types.h) and libblosc-dev
#   libboost-dev    openvdb/math/Math.h includes <boost/numeric/conversion/conversion_traits.hpp>,
#                   and libopenvdb-dev does not depend on it
#
# Debian ships no openvdb.pc, and its FindOpenVDB.cmake (in lib/<arch>/cmake/OpenVDB, not on the
# module path) is unusable here: it calls find_package(TBB REQUIRED) and find_package(Boost REQUIRED
# COMPONENTS iostreams), so a machine without libboost-iostreams-dev fails the whole configure, and
# it sets BUILD_SHARED_LIBS in the caller's scope. So the library and headers are found directly.

find_path(POLYVOX_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_library(POLYVOX_OPENVDB_LIBRARY openvdb)
find_path(POLYVOX_OPENVDB_BOOST_INCLUDE_DIR boost/numeric/conversion/conversion_traits.hpp)
find_path(POLYVOX_OPENVDB_IMATH_INCLUDE_DIR Imath/half.h)
find_package(TBB CONFIG QUIET)

set(_polyvox_openvdb_missing "")
foreach(_var POLYVOX_OPENVDB_INCLUDE_DIR POLYVOX_OPENVDB_LIBRARY POLYVOX_OPENVDB_BOOST_INCLUDE_DIR
             POLYVOX_OPENVDB_IMATH_INCLUDE_DIR)
  if(NOT ${_var})
    list(APPEND _polyvox_openvdb_missing ${_var})
  endif()
endforeach()
if(NOT TARGET TBB::tbb)
  list(APPEND _polyvox_openvdb_missing "TBB::tbb (TBBConfig.cmake)")
endif()
if(NOT TARGET benchmark::benchmark)
  list(APPEND _polyvox_openvdb_missing "benchmark::benchmark")
endif()
if(NOT TARGET polyvox_reference)
  list(APPEND _polyvox_openvdb_missing "polyvox_reference")
endif()

if(_polyvox_openvdb_missing)
  list(JOIN _polyvox_openvdb_missing ", " _polyvox_openvdb_missing)
  message(STATUS "bench_openvdb skipped (not found: ${_polyvox_openvdb_missing}); "
                 "on Debian: apt-get install libopenvdb-dev libboost-dev")
else()
  message(STATUS "bench_openvdb: OpenVDB ${POLYVOX_OPENVDB_LIBRARY}")
  add_executable(bench_openvdb ${CMAKE_CURRENT_LIST_DIR}/bench_openvdb.cpp)
  target_include_directories(bench_openvdb SYSTEM PRIVATE ${POLYVOX_OPENVDB_INCLUDE_DIR}
                             ${POLYVOX_OPENVDB_BOOST_INCLUDE_DIR} ${POLYVOX_OPENVDB_IMATH_INCLUDE_DIR})
  target_link_libraries(bench_openvdb PRIVATE ${POLYVOX_OPENVDB_LIBRARY} TBB::tbb benchmark::benchmark
                                              polyvox_reference polyvox_warnings)
  set_target_properties(bench_openvdb PROPERTIES OUTPUT_NAME bench_openvdb
                                                 RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
unset(_polyvox_openvdb_missing)
