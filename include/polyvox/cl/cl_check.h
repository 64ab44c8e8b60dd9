// cl_check.h — every OpenCL call goes through PV_CHECK_CL, so a failure names the call,
// the error code as text and where it happened.
#pragma once

#include <CL/cl.h>

#include <stdexcept>
#include <string>

namespace pv::cl {

// Thrown for any failed OpenCL call; what() is the whole story for the log.
class ClError : public std::runtime_error {
public:
    ClError(std::string message, cl_int code) : std::runtime_error(std::move(message)), code_(code) {}
    cl_int code() const { return code_; }

private:
    cl_int code_;
};

// "CL_OUT_OF_RESOURCES" for -5; "CL_UNKNOWN_ERROR(-1234)" for codes no header names.
std::string error_name(cl_int code);

[[noreturn]] void throw_cl_error(const char* call, cl_int code, const char* file, int line);

}  // namespace pv::cl

// For calls that return a status code.
#define PV_CHECK_CL(call)                                                                                    \
    do {                                                                                                     \
        const cl_int pv_cl_status_ = (call);                                                                 \
        if (pv_cl_status_ != CL_SUCCESS) ::pv::cl::throw_cl_error(#call, pv_cl_status_, __FILE__, __LINE__); \
    } while (0)

// For calls that report through an out-parameter: `x = clCreateBuffer(..., &err); PV_CHECK_CL_ERR(...)`.
#define PV_CHECK_CL_ERR(what, status)                                                             \
    do {                                                                                          \
        if ((status) != CL_SUCCESS) ::pv::cl::throw_cl_error(what, (status), __FILE__, __LINE__); \
    } while (0)
