# libFuzzer targets, built only when the compiler is clang and links -fsanitize=fuzzer (Debian:
# scripts/packages-fuzz.txt; configure with CXX=clang++). `ctest -L fuzz` runs each for a bounded
# time (POLYVOX_FUZZ_SECONDS, default 30) from the committed scene files as seeds.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles("#include <cstdint>
#include <cstddef>
extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }" POLYVOX_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT POLYVOX_HAVE_LIBFUZZER)
  message(STATUS "tests/fuzz: clang cannot link -fsanitize=fuzzer (install scripts/packages-fuzz.txt); no fuzz targets")
  return()
endif()

set(POLYVOX_FUZZ_SECONDS 30 CACHE STRING "How long each `ctest -L fuzz` run fuzzes")
set(POLYVOX_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)

# The reader's sources compiled with the fuzzing flags (not the polyvox_scene library, which is
# built without sanitizers and with the checksum comparison).
add_executable(scene_reader_fuzz scene_reader_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/interchange/scene_file.cpp)
target_compile_options(scene_reader_fuzz PRIVATE ${POLYVOX_FUZZ_FLAGS})
target_link_options(scene_reader_fuzz PRIVATE ${POLYVOX_FUZZ_FLAGS})
target_compile_definitions(scene_reader_fuzz PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
target_include_directories(scene_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(scene_reader_fuzz PRIVATE PkgConfig::XXHASH PkgConfig::ZSTD glm::glm polyvox_opencl)

# libFuzzer adds what it finds to the first folder (in the build tree); the seeds are only read.
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/scene_reader_corpus")
file(MAKE_DIRECTORY ${corpus})
add_test(NAME scene_reader_fuzz
         COMMAND scene_reader_fuzz -max_total_time=${POLYVOX_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
                 ${corpus} ${PROJECT_SOURCE_DIR}/assets/scenes)
set_tests_properties(scene_reader_fuzz PROPERTIES LABELS fuzz TIMEOUT 600)
