include(PolyvoxTestFallback)

polyvox_add_test(NAME xr_tests LABEL xr
  SOURCES xr_check_test.cpp runtime_probe_test.cpp
  LIBS polyvox_xr)
