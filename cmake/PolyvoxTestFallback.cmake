# Lets tests/render and tests/xr configure before tests/CMakeLists.txt defines polyvox_add_test
# (e.g. a scratch build of just the render/xr pieces). Same signature; the real one wins when present.
if(NOT COMMAND polyvox_add_test)
  function(polyvox_add_test)
    cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main polyvox_warnings)
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL})
  endfunction()
endif()
