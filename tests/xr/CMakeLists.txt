# Host-only tests of the XR layer: no runtime, no GL, no window. Labelled unit too, so the
# sanitizer pass runs them.
polyvox_add_test(NAME xr_tests LABEL xr
  SOURCES xr_check_test.cpp runtime_probe_test.cpp input_mapping_test.cpp xr_math_test.cpp bindings_test.cpp
          session_state_test.cpp input_script_test.cpp desktop_simulator_test.cpp
  LIBS polyvox_xr)
target_compile_definitions(xr_tests PRIVATE POLYVOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(xr_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_property(TEST xr_tests APPEND PROPERTY LABELS unit)
add_dependencies(polyvox_unit_tests xr_tests)

# The end-to-end harness's helpers: the remote-driver client and the checker.
add_executable(polyvox_xr_remote_client remote_client.cpp)
target_include_directories(polyvox_xr_remote_client PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polyvox_xr_remote_client PRIVATE polyvox_xr polyvox_warnings)
add_executable(polyvox_xr_e2e_check e2e_check.cpp)
target_link_libraries(polyvox_xr_e2e_check PRIVATE polyvox_xr polyvox_gl polyvox_warnings)

if(TARGET polyvox)
  set(_no_runtime "XR_RUNTIME_JSON=${CMAKE_BINARY_DIR}/no-such-runtime.json")
  set(_pocl "POCL_CACHE_DIR=${PROJECT_SOURCE_DIR}/build/pocl-cache")
  # No runtime: polyvox says why in one line and runs the desktop simulator (on a virtual display).
  add_test(NAME xr_no_runtime_falls_back_to_desktop
    COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:polyvox> --frames 3
            --input-log ${CMAKE_CURRENT_BINARY_DIR}/desktop-input.jsonl)
  set_tests_properties(xr_no_runtime_falls_back_to_desktop PROPERTIES LABELS xr ENVIRONMENT "${_no_runtime};${_pocl}"
    PASS_REGULAR_EXPRESSION "OpenXR not used \\(xrCreateInstance returned XR_ERROR_RUNTIME_UNAVAILABLE[^\n]*\\); painting in the desktop window.*desktop session ended after 3 frames")
  # Stop signals end the desktop session cleanly: the recovery file, --voxels, --eye-shots, 128 + N.
  add_test(NAME desktop_stops_on_signals
    COMMAND xvfb-run -a -s "-screen 0 1280x800x24" bash ${CMAKE_CURRENT_SOURCE_DIR}/desktop_signals.sh
            $<TARGET_FILE:polyvox> ${CMAKE_CURRENT_BINARY_DIR}/desktop-signals)
  set_tests_properties(desktop_stops_on_signals PROPERTIES LABELS "xr;crash" TIMEOUT 300
    ENVIRONMENT "${_no_runtime};${_pocl}" PASS_REGULAR_EXPRESSION "desktop_stops_on_signals: PASS")
  # --xr insists: no fallback, a message naming the result.
  add_test(NAME xr_required_without_runtime_fails COMMAND $<TARGET_FILE:polyvox> --xr --frames 1)
  set_tests_properties(xr_required_without_runtime_fails PROPERTIES LABELS xr ENVIRONMENT "${_no_runtime};${_pocl}"
    PASS_REGULAR_EXPRESSION "polyvox: --xr: xrCreateInstance returned XR_ERROR_RUNTIME_UNAVAILABLE")
  # Scripted input, headless: the same struct from a timeline file.
  add_test(NAME xr_replay_timeline
    COMMAND $<TARGET_FILE:polyvox> replay ${PROJECT_SOURCE_DIR}/assets/input/xr-e2e.json --fps 20
            --input-log ${CMAKE_CURRENT_BINARY_DIR}/replay-input.jsonl --png ${CMAKE_CURRENT_BINARY_DIR}/replay.png
            --size 160x120)
  set_tests_properties(xr_replay_timeline PROPERTIES LABELS xr ENVIRONMENT "${_pocl}"
    PASS_REGULAR_EXPRESSION "replayed [0-9]+ frames of .*xr-e2e.json")

  # Against a real runtime: Monado in a Debian 13 chroot (scripts/xr-runtime). Needs root and, the
  # first time, Debian's mirrors; fails saying so when it cannot set up.
  add_test(NAME xr_runtime_e2e
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime_e2e.sh ${CMAKE_BINARY_DIR} main)
  set_tests_properties(xr_runtime_e2e PROPERTIES LABELS xr TIMEOUT 900 RUN_SERIAL TRUE)
  # The same chroot, with faults mid-stroke (issue 14): the runtime killed (the recovery file at
  # once, 10 tries to rebuild, exit 3 with the outputs), then SIGTERM to polyvox (exit 143).
  add_test(NAME xr_runtime_faults
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime_e2e.sh ${CMAKE_BINARY_DIR} lost sigterm)
  set_tests_properties(xr_runtime_faults PROPERTIES LABELS "xr;crash" TIMEOUT 900 RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "xr_runtime_e2e: PASS \\(lost sigterm\\)")
endif()
