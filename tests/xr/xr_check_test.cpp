#include "polyvox/xr/xr_check.h"

#include <gtest/gtest.h>

#include <string>

namespace {

XrResult returns(XrResult r) { return r; }

TEST(XrCheck, NamesResultsWithoutAnInstance) {
    EXPECT_EQ(pv::xr::result_name(XR_ERROR_RUNTIME_UNAVAILABLE), "XR_ERROR_RUNTIME_UNAVAILABLE");
    EXPECT_EQ(pv::xr::result_name(XR_SUCCESS), "XR_SUCCESS");
    EXPECT_EQ(pv::xr::result_name(XR_SESSION_LOSS_PENDING), "XR_SESSION_LOSS_PENDING");
    EXPECT_EQ(pv::xr::result_name(static_cast<XrResult>(-999999)), "XrResult(-999999)");
}

TEST(XrCheck, PassesSuccessCodesThrough) {
    EXPECT_EQ(PV_CHECK_XR(returns(XR_SUCCESS)), XR_SUCCESS);
    EXPECT_EQ(PV_CHECK_XR(returns(XR_TIMEOUT_EXPIRED)), XR_TIMEOUT_EXPIRED);
}

TEST(XrCheck, ThrowsNamingCallResultAndLocation) {
    try {
        PV_CHECK_XR(returns(XR_ERROR_INSTANCE_LOST));
        FAIL() << "PV_CHECK_XR did not throw";
    } catch (const pv::xr::XrError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.result(), XR_ERROR_INSTANCE_LOST);
        EXPECT_NE(what.find("returns(XR_ERROR_INSTANCE_LOST)"), std::string::npos) << what;
        EXPECT_NE(what.find("failed with XR_ERROR_INSTANCE_LOST"), std::string::npos) << what;
        EXPECT_NE(what.find("xr_check_test.cpp:"), std::string::npos) << what;
    }
}

TEST(XrCheck, ErrorIsARuntimeError) {
    EXPECT_THROW(PV_CHECK_XR(returns(XR_ERROR_VALIDATION_FAILURE)), std::runtime_error);
}

}  // namespace
