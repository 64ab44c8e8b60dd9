# libFuzzer targets, built only when the compiler is clang and links -fsanitize=fuzzer: the asan
# preset (clang, scripts/packages.txt) builds them, and scripts/fuzz runs them. `ctest -L fuzz`
# runs each for a bounded time (POLYVOX_FUZZ_SECONDS, default 30) from the committed files as seeds.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles("#include <cstdint>
#include <cstddef>
extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }" POLYVOX_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT POLYVOX_HAVE_LIBFUZZER)
  message(STATUS "tests/fuzz: clang cannot link -fsanitize=fuzzer (the asan preset uses clang; scripts/packages.txt installs it); no fuzz targets")
  return()
endif()

set(POLYVOX_FUZZ_SECONDS 30 CACHE STRING "How long each `ctest -L fuzz` run fuzzes")
set(POLYVOX_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)

# The reader's sources compiled with the fuzzing flags and FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
# (which skips the checksum comparison, so that the fuzzer gets past it), not the polyvox_scene
# library.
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

# The stroke-script and input-timeline readers, from memory, seeded from the committed scripts
# and timelines: their sources (and the JSON checks they share) compiled with the fuzzing flags;
# the rest of their libraries as built.
set(json_input_sources ${PROJECT_SOURCE_DIR}/src/core/json_input.cpp ${PROJECT_SOURCE_DIR}/src/core/files.cpp)
add_executable(stroke_script_fuzz stroke_script_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/interchange/replay.cpp
               ${json_input_sources})
target_link_libraries(stroke_script_fuzz PRIVATE polyvox_interchange)
add_executable(input_timeline_fuzz input_timeline_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/input/input_script.cpp
               ${json_input_sources})
target_link_libraries(input_timeline_fuzz PRIVATE polyvox_input nlohmann_json::nlohmann_json)
foreach(target stroke_script_fuzz input_timeline_fuzz)
  target_compile_options(${target} PRIVATE ${POLYVOX_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${POLYVOX_FUZZ_FLAGS})
endforeach()
foreach(pair "stroke_script_fuzz;strokes" "input_timeline_fuzz;input")
  list(GET pair 0 target)
  list(GET pair 1 seeds)
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/${target}_corpus")
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME ${target}
           COMMAND ${target} -max_total_time=${POLYVOX_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
                   ${corpus} ${PROJECT_SOURCE_DIR}/assets/${seeds})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()

# The mesh importer from memory (Assimp as Debian builds it; the importer's own sources with the
# fuzzing flags), seeded from tiny cubes in every format it reads (tests/fuzz/mesh_seeds).
add_executable(mesh_import_fuzz mesh_import_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/interchange/mesh_import.cpp
               ${PROJECT_SOURCE_DIR}/src/interchange/mesh_import_precheck.cpp
               ${PROJECT_SOURCE_DIR}/src/interchange/mesh_import_voxeliser.cpp
               ${PROJECT_SOURCE_DIR}/src/interchange/mesh_import_texture.cpp
               ${PROJECT_SOURCE_DIR}/src/interchange/image_decoder.cpp
               ${PROJECT_SOURCE_DIR}/src/interchange/scene_file.cpp ${PROJECT_SOURCE_DIR}/src/core/files.cpp)
target_compile_options(mesh_import_fuzz PRIVATE ${POLYVOX_FUZZ_FLAGS})
target_link_options(mesh_import_fuzz PRIVATE ${POLYVOX_FUZZ_FLAGS})
target_include_directories(mesh_import_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(mesh_import_fuzz PRIVATE assimp::assimp nlohmann_json::nlohmann_json PkgConfig::XXHASH
                      PkgConfig::ZSTD glm::glm polyvox_opencl)
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/mesh_import_corpus")
file(MAKE_DIRECTORY ${corpus})
add_test(NAME mesh_import_fuzz
         COMMAND mesh_import_fuzz -max_total_time=${POLYVOX_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
                 ${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_seeds)
set_tests_properties(mesh_import_fuzz PROPERTIES LABELS fuzz TIMEOUT 600 ENVIRONMENT
                     "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_assimp.supp")
