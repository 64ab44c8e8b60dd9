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

std::string version_text(XrVersion v) {
    return std::to_string(XR_VERSION_MAJOR(v)) + "." + std::to_string(XR_VERSION_MINOR(v)) + "." +
           std::to_string(XR_VERSION_PATCH(v));
}

bool means_no_runtime(XrResult result) {
    return result == XR_ERROR_RUNTIME_UNAVAILABLE || result == XR_ERROR_RUNTIME_FAILURE ||
           result == XR_ERROR_INSTANCE_LOST;
}

std::string result_text(XrInstance instance, XrResult result) {
    if (instance != XR_NULL_HANDLE) {
        char buffer[XR_MAX_RESULT_STRING_SIZE] = {};
        if (XR_SUCCEEDED(xrResultToString(instance, result, buffer)) && buffer[0] != '\0') return buffer;
    }
    return result_name(result);
}

XrResult check_xr(XrInstance instance, XrResult result, const char* call_text, const char* file, int line) {
    if (XR_FAILED(result)) {
        throw XrError(result, std::string(call_text) + " failed with " + result_text(instance, result) +
                                  " at " + file + ":" + std::to_string(line));
    }
    return result;
}

}  // namespace pv::xr
