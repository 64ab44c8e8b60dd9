// cl_device.h — which OpenCL devices exist and which one PolyVox uses.
#pragma once

#include <CL/cl.h>

#include <string>
#include <string_view>
#include <vector>

namespace pv::cl {

struct DeviceInfo {
    cl_platform_id platform = nullptr;
    cl_device_id device = nullptr;
    std::string platform_name;
    std::string device_name;
    std::string device_version;  // "OpenCL 3.0 PoCL ..."
    std::string c_version;       // "OpenCL C 1.2 ..."
    cl_device_type type = 0;
    cl_uint compute_units = 0;
    cl_ulong global_mem_bytes = 0;
    cl_ulong max_alloc_bytes = 0;
    size_t max_work_group_size = 0;
    bool gl_sharing = false;                     // cl_khr_gl_sharing, for the renderer's data path
    bool correctly_rounded_divide_sqrt = false;  // kernels then match the CPU reference bit for bit

    bool is_gpu() const { return (type & CL_DEVICE_TYPE_GPU) != 0; }
    std::string type_name() const;
};

// Every device of every platform. No platform at all is an empty list, not an error.
std::vector<DeviceInfo> list_devices();

struct DeviceChoice {
    DeviceInfo device;
    std::string reason;  // one sentence for `polyvox --info` and the log
};

// A GPU if one exists, else the first CPU device (PoCL here). `preference` — from --cl-device or
// POLYVOX_CL_DEVICE — is a case-insensitive substring of the platform or device name and wins
// when it matches; when it matches nothing, that is an error naming what was asked and what exists.
DeviceChoice choose_device(const std::vector<DeviceInfo>& devices, std::string_view preference);

// The preference from the environment (POLYVOX_CL_DEVICE), or empty.
std::string preference_from_environment();

}  // namespace pv::cl
