// test_runtime.h — the OpenCL runtime and helpers every device test shares.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "polyvox/cl/cl_runtime.h"
#include "polyvox/voxel_state/validator.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::test {

// One runtime per test process (building programs once); throws — failing the test — when no
// OpenCL device exists.
cl::Runtime& runtime();

// The text of tests/kernels/<name>, for test-only kernels.
std::string test_kernel_source(const std::string& name);

// Builds tests/kernels/<name> with the usual include paths.
cl_program test_program(const std::string& name);

}  // namespace pv::test

// Fails the test with every violation when the Voxel State is inconsistent.
#define PV_EXPECT_VALID(state)                                                        \
    do {                                                                              \
        const ::pv::ValidationReport pv_report_ = ::pv::validate((state).snapshot()); \
        EXPECT_TRUE(pv_report_.ok()) << pv_report_.to_string();                       \
        EXPECT_EQ(pv_report_.used_nodes + pv_report_.free_nodes, (state).capacity()); \
    } while (0)
