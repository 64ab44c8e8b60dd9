#include <gtest/gtest.h>

#include "polyvox/cl/cl_check.h"

namespace pv::cl {
namespace {

TEST(ClCheck, NamesErrorCodes) {
    EXPECT_EQ(error_name(CL_SUCCESS), "CL_SUCCESS");
    EXPECT_EQ(error_name(CL_OUT_OF_RESOURCES), "CL_OUT_OF_RESOURCES");
    EXPECT_EQ(error_name(CL_INVALID_KERNEL_ARGS), "CL_INVALID_KERNEL_ARGS");
    EXPECT_EQ(error_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR");
    EXPECT_EQ(error_name(-9999), "CL_UNKNOWN_ERROR(-9999)");
}

cl_int failing_call() { return CL_MEM_OBJECT_ALLOCATION_FAILURE; }

TEST(ClCheck, AFailedCallNamesTheCallTheCodeAndTheLine) {
    try {
        PV_CHECK_CL(failing_call());
        FAIL();
    } catch (const ClError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.code(), CL_MEM_OBJECT_ALLOCATION_FAILURE);
        EXPECT_NE(what.find("failing_call()"), std::string::npos) << what;
        EXPECT_NE(what.find("CL_MEM_OBJECT_ALLOCATION_FAILURE"), std::string::npos) << what;
        EXPECT_NE(what.find("cl_check_test.cpp:"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(PV_CHECK_CL(CL_SUCCESS));
}

}  // namespace
}  // namespace pv::cl
