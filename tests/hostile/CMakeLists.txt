# The hostile-input corpus (tests/hostile/cases_*.py, run by hostile.py): every case runs the real
# binary with an input made to break it and checks the exit code, the message, a time and a memory
# bound, and that nothing else was written or lost. .ci/run runs it again on the AddressSanitizer +
# UBSan build (scripts/hostile).
add_test(NAME hostile_inputs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile.py $<TARGET_FILE:polyvox> -j 2)
set_tests_properties(hostile_inputs PROPERTIES LABELS hostile TIMEOUT 1800
                     ENVIRONMENT "POCL_CACHE_DIR=${POLYVOX_POCL_CACHE}")
