#include "polyvox/xr/xr_check.h"

#include <openxr/openxr_reflection.h>

namespace pv::xr {

std::string result_name(XrResult result) {
    // clang-format off
#define PV_XR_RESULT_CASE(name, value) case name: return #name;
    switch (result) {
        XR_LIST_ENUM_XrResult(PV_XR_RESULT_CASE)
        default: break;
    }
#undef PV_XR_RESULT_CASE
    // clang-format on
    return "XrResult(" + std::to_string(static_cast<int>(result)) + ")";
}

XrResult check_xr(XrResult result, const char* call_text, const char* file, int line) {
    if (XR_FAILED(result)) {
        throw XrError(result, std::string(call_text) + " failed with " + result_name(result) + " at " + file +
                                  ":" + std::to_string(line));
    }
    return result;
}

}  // namespace pv::xr
