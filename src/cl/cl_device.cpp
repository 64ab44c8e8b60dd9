#include "polyvox/cl/cl_device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include <CL/cl_ext.h>

#include "polyvox/cl/cl_check.h"

namespace pv::cl {
namespace {

std::string platform_string(cl_platform_id platform, cl_platform_info what) {
    size_t size = 0;
    PV_CHECK_CL(clGetPlatformInfo(platform, what, 0, nullptr, &size));
    std::string text(size, '\0');
    PV_CHECK_CL(clGetPlatformInfo(platform, what, size, text.data(), nullptr));
    while (!text.empty() && text.back() == '\0') text.pop_back();
    return text;
}

std::string device_string(cl_device_id device, cl_device_info what) {
    size_t size = 0;
    PV_CHECK_CL(clGetDeviceInfo(device, what, 0, nullptr, &size));
    std::string text(size, '\0');
    PV_CHECK_CL(clGetDeviceInfo(device, what, size, text.data(), nullptr));
    while (!text.empty() && text.back() == '\0') text.pop_back();
    return text;
}

template <typename T>
T device_value(cl_device_id device, cl_device_info what) {
    T value{};
    PV_CHECK_CL(clGetDeviceInfo(device, what, sizeof(T), &value, nullptr));
    return value;
}

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

}  // namespace

std::string DeviceInfo::type_name() const {
    if (type & CL_DEVICE_TYPE_GPU) return "GPU";
    if (type & CL_DEVICE_TYPE_CPU) return "CPU";
    if (type & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
    return "other";
}

std::vector<DeviceInfo> list_devices() {
    cl_uint platform_count = 0;
    const cl_int status = clGetPlatformIDs(0, nullptr, &platform_count);
    // The ICD loader reports "no platform" as an error code; for us it is simply an empty list.
    if (status == CL_PLATFORM_NOT_FOUND_KHR || platform_count == 0) return {};
    PV_CHECK_CL(status);
    std::vector<cl_platform_id> platforms(platform_count);
    PV_CHECK_CL(clGetPlatformIDs(platform_count, platforms.data(), nullptr));

    std::vector<DeviceInfo> devices;
    for (cl_platform_id platform : platforms) {
        cl_uint device_count = 0;
        const cl_int found = clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 0, nullptr, &device_count);
        if (found == CL_DEVICE_NOT_FOUND) continue;
        PV_CHECK_CL(found);
        std::vector<cl_device_id> ids(device_count);
        PV_CHECK_CL(clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, device_count, ids.data(), nullptr));
        const std::string platform_name = platform_string(platform, CL_PLATFORM_NAME);
        for (cl_device_id id : ids) {
            DeviceInfo info;
            info.platform = platform;
            info.device = id;
            info.platform_name = platform_name;
            info.device_name = device_string(id, CL_DEVICE_NAME);
            info.device_version = device_string(id, CL_DEVICE_VERSION);
            info.c_version = device_string(id, CL_DEVICE_OPENCL_C_VERSION);
            info.type = device_value<cl_device_type>(id, CL_DEVICE_TYPE);
            info.compute_units = device_value<cl_uint>(id, CL_DEVICE_MAX_COMPUTE_UNITS);
            info.global_mem_bytes = device_value<cl_ulong>(id, CL_DEVICE_GLOBAL_MEM_SIZE);
            info.max_alloc_bytes = device_value<cl_ulong>(id, CL_DEVICE_MAX_MEM_ALLOC_SIZE);
            info.max_work_group_size = device_value<size_t>(id, CL_DEVICE_MAX_WORK_GROUP_SIZE);
            info.correctly_rounded_divide_sqrt =
                (device_value<cl_device_fp_config>(id, CL_DEVICE_SINGLE_FP_CONFIG) &
                 CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT) != 0;
            info.gl_sharing =
                device_string(id, CL_DEVICE_EXTENSIONS).find("cl_khr_gl_sharing") != std::string::npos;
            devices.push_back(std::move(info));
        }
    }
    return devices;
}

DeviceChoice choose_device(const std::vector<DeviceInfo>& devices, std::string_view preference) {
    if (devices.empty())
        throw std::runtime_error(
            "no OpenCL device found: install an OpenCL driver (scripts/setup installs PoCL, "
            "package pocl-opencl-icd) and check `clinfo -l`");
    if (!preference.empty()) {
        const std::string wanted = lower(preference);
        for (const DeviceInfo& d : devices) {
            if (lower(d.device_name).find(wanted) != std::string::npos ||
                lower(d.platform_name).find(wanted) != std::string::npos)
                return {d, "it matches the requested device \"" + std::string(preference) + "\""};
        }
        std::string known;
        for (const DeviceInfo& d : devices) known += "\n  " + d.platform_name + " / " + d.device_name;
        throw std::runtime_error("no OpenCL device matches \"" + std::string(preference) +
                                 "\" (from --cl-device or POLYVOX_CL_DEVICE); devices found:" + known);
    }
    for (const DeviceInfo& d : devices)
        if (d.is_gpu()) return {d, "it is the first GPU"};
    for (const DeviceInfo& d : devices)
        if (d.type & CL_DEVICE_TYPE_CPU) return {d, "no GPU was found, so the first CPU device is used"};
    return {devices.front(), "no GPU or CPU device was found, so the first device is used"};
}

std::string preference_from_environment() {
    const char* value = std::getenv("POLYVOX_CL_DEVICE");
    return value ? std::string(value) : std::string();
}

}  // namespace pv::cl
