# scripts/check-layering (the module dependency table): the real tree must follow it, and the checker
# itself is tested on fixture trees: `good` passes, each bad_* (laid over a copy of good) fails and
# names the offending file and line. The fixtures are never compiled. Regexes are Python's; they
# avoid ';' (a CMake list separator), and [.] [(] [)] stand for literal characters.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

set(_layering_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_test(NAME layering_tree COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/check-layering"
                                    "${PROJECT_SOURCE_DIR}")
set_tests_properties(layering_tree PROPERTIES LABELS unit)

# polyvox_layering_test(NAME [--over good] FIXTURE EXPECT_RC EXPECT_REGEX...)
function(polyvox_layering_test name)
  add_test(NAME layering_${name}
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/run_checker_test.py" ${ARGN})
  set_tests_properties(layering_${name} PROPERTIES LABELS unit)
endfunction()

set(_good "${_layering_fixtures}/good")
polyvox_layering_test(good "${_good}" 0 "^check-layering: OK, ")
polyvox_layering_test(bad_include --over "${_good}" "${_layering_fixtures}/bad_include" 1
  "^include/polyvox/ui/panel[.]h:4: module 'ui' may not include 'render' [(]polyvox/render/view[.]h[)]. ui may use: core, input, gl$"
  "^src/cl/device[.]cpp:3: module 'cl' may not include 'gpu' [(]polyvox/gpu/node[.]h[)]"
  "^check-layering: 2 violation")
polyvox_layering_test(bad_relative --over "${_good}" "${_layering_fixtures}/bad_relative" 1
  "^src/ui/panel[.]cpp:2: module 'ui' includes .[.][.]/render/view_local[.]h., which leaves src/ui/"
  "^check-layering: 1 violation")
polyvox_layering_test(bad_openxr --over "${_good}" "${_layering_fixtures}/bad_openxr" 1
  "^src/ui/xr_peek[.]cpp:3: module 'ui' may not include OpenXR headers"
  "^src/render/CMakeLists[.]txt:4: target polyvox_renderer [(]render[)] links OpenXR::openxr_loader"
  "^check-layering: 2 violation")
polyvox_layering_test(bad_link --over "${_good}" "${_layering_fixtures}/bad_link" 1
  "^src/ui/CMakeLists[.]txt:9: target polyvox_ui [(]ui[)] links polyvox_renderer [(]render[)]. ui may use: core, input, gl$"
  "^check-layering: 1 violation")
polyvox_layering_test(bad_module --over "${_good}" "${_layering_fixtures}/bad_module" 1
  "^include/polyvox/util/: unknown module 'util'"
  "^src/core/util_user[.]cpp:2: module 'core' includes unknown module 'util'"
  "^check-layering: 2 violation")
