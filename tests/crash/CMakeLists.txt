# Crash safety (issue 14): polyvox killed with SIGKILL at random points keeps every stroke up to its
# last autosave in the recovery file; SIGTERM loses nothing. Needs PoCL and headless EGL (like the
# render tests); fails, never skips, when something is missing.
add_executable(polyvox_crash_open open_scenes.cpp)
target_link_libraries(polyvox_crash_open PRIVATE polyvox_scene polyvox_warnings)

if(TARGET polyvox)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME crash_safety
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety.py $<TARGET_FILE:polyvox>
            $<TARGET_FILE:polyvox_crash_open> ${PROJECT_SOURCE_DIR}/assets/input/crash-strokes.json
            ${CMAKE_CURRENT_SOURCE_DIR}/empty-timeline.json ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(crash_safety PROPERTIES LABELS "crash;render" TIMEOUT 300
    ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}"
    PASS_REGULAR_EXPRESSION "crash_safety: PASS" FAIL_REGULAR_EXPRESSION "crash_safety: FAIL")
endif()
