# The desktop painting mode driven as a user drives it (label desktop): each test starts its own
# Xvfb, sends mouse and keys with xdotool and reads screenshots (xwd) and the voxels polyvox writes
# on SIGTERM. Python 3, standard library only. They fail, never skip, when Xvfb, xdotool or xwd is
# missing (scripts/packages.txt). One at a time (RESOURCE_LOCK), beside other tests: nothing in them
# is timed but the start (180 s), so sharing the cores only makes them slower.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_desktop_env "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE};XR_RUNTIME_JSON=${CMAKE_BINARY_DIR}/no-such-runtime.json")

# The plumbing alone (Xvfb, xdotool, our XWD reader on xlogo's window), no polyvox: when this
# fails, the others' failures are not about polyvox.
add_test(NAME desktop_harness
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/harness_selftest.py ${CMAKE_CURRENT_BINARY_DIR}/harness)
set_tests_properties(desktop_harness PROPERTIES LABELS desktop RESOURCE_LOCK desktop_window TIMEOUT 120
  PASS_REGULAR_EXPRESSION "desktop_harness: PASS" FAIL_REGULAR_EXPRESSION "desktop_harness: FAIL")

if(TARGET polyvox)
  set(_reference "${CMAKE_CURRENT_BINARY_DIR}/sphere-reference.csv")
  # The ball alone, headless: what an undone stroke must give back and what strokes are compared with.
  add_test(NAME desktop_reference
    COMMAND $<TARGET_FILE:polyvox> replay ${CMAKE_CURRENT_SOURCE_DIR}/sphere_scene.json --voxels ${_reference})
  set_tests_properties(desktop_reference PROPERTIES LABELS desktop RESOURCE_LOCK desktop_window TIMEOUT 300
    ENVIRONMENT "${_desktop_env}" FIXTURES_SETUP desktop_sphere)

  foreach(_test session tools)
    add_test(NAME desktop_${_test}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/desktop_${_test}_test.py $<TARGET_FILE:polyvox>
              ${_reference} ${CMAKE_CURRENT_BINARY_DIR}/${_test})
    set_tests_properties(desktop_${_test} PROPERTIES LABELS desktop RESOURCE_LOCK desktop_window TIMEOUT 300
      ENVIRONMENT "${_desktop_env}" FIXTURES_REQUIRED desktop_sphere
      PASS_REGULAR_EXPRESSION "desktop_${_test}: PASS" FAIL_REGULAR_EXPRESSION "desktop_${_test}: FAIL")
  endforeach()
endif()
