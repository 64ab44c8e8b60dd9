// test_pch.cpp — the one source of polyvox_test_pch, the target whose precompiled header (GoogleTest,
// GLM, the common standard headers) every test program reuses (tests/CMakeLists.txt).
