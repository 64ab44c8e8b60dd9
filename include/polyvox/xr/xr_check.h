#pragma once

#include <openxr/openxr.h>

#include <stdexcept>
#include <string>

namespace pv::xr {

// The enum's name ("XR_ERROR_RUNTIME_UNAVAILABLE"), or "XrResult(<n>)" for values this header's
// OpenXR version does not know. Needs no XrInstance, unlike xrResultToString, so it also works
// when xrCreateInstance itself failed.
std::string result_name(XrResult result);

// Carries the XrResult so callers can tell "no runtime" from real failures without parsing text.
class XrError : public std::runtime_error {
public:
    XrError(XrResult result, const std::string& message) : std::runtime_error(message), result_(result) {}
    XrResult result() const noexcept { return result_; }

private:
    XrResult result_;
};

// Throws XrError naming the call, its result and where it was made, when `result` is a failure.
// Success codes (XR_SESSION_LOSS_PENDING, XR_TIMEOUT_EXPIRED...) are returned for the caller to act on.
XrResult check_xr(XrResult result, const char* call_text, const char* file, int line);

// "1.0.27": an XrVersion as the runtime and the logs name it.
std::string version_text(XrVersion v);

// Whether a failed xrCreateInstance means "no usable runtime here" (the desktop fallback applies).
bool means_no_runtime(XrResult result);

// The runtime's own name for `result` (xrResultToString) when `instance` is live, else result_name.
std::string result_text(XrInstance instance, XrResult result);

// As check_xr, but names the result with xrResultToString on `instance`.
XrResult check_xr(XrInstance instance, XrResult result, const char* call_text, const char* file, int line);

}  // namespace pv::xr

#define PV_CHECK_XR(call) ::pv::xr::check_xr((call), #call, __FILE__, __LINE__)
// For calls made while an XrInstance exists: the message uses the runtime's xrResultToString.
#define PV_CHECK_XR_I(instance, call) ::pv::xr::check_xr((instance), (call), #call, __FILE__, __LINE__)
