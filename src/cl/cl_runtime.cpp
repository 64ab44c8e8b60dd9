#include "polyvox/cl/cl_runtime.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace pv::cl {
namespace fs = std::filesystem;

namespace {

std::string build_log(cl_program program, cl_device_id device) {
    size_t size = 0;
    if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size) != CL_SUCCESS)
        return {};
    std::string log(size, '\0');
    if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, size, log.data(), nullptr) != CL_SUCCESS)
        return {};
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

}  // namespace

Runtime::Runtime(DeviceChoice choice) : choice_(std::move(choice)) {
    cl_int status = CL_SUCCESS;
    const cl_context_properties properties[] = {
        CL_CONTEXT_PLATFORM, reinterpret_cast<cl_context_properties>(choice_.device.platform), 0};
    context_ = Context(clCreateContext(properties, 1, &choice_.device.device, nullptr, nullptr, &status));
    PV_CHECK_CL_ERR("clCreateContext", status);
    // OpenCL 1.2 entry point on purpose: it exists on every driver PolyVox targets.
    queue_ = Queue(clCreateCommandQueue(context_.get(), choice_.device.device, 0, &status));
    PV_CHECK_CL_ERR("clCreateCommandQueue", status);
}

Runtime Runtime::create(std::string_view preference) {
    const std::string from_env = preference_from_environment();
    return Runtime(
        choose_device(list_devices(), preference.empty() ? std::string_view(from_env) : preference));
}

cl_program Runtime::program_from_file(const std::string& relative_path, const std::string& options) {
    return program_from_source("kernels/" + relative_path, read_data_file("kernels/" + relative_path),
                               options);
}

cl_program Runtime::program_from_source(const std::string& name, const std::string& source,
                                        const std::string& options) {
    const std::string key = name + '\n' + options + '\n' + std::to_string(std::hash<std::string>{}(source));
    ProgramCache& cache = *programs_;
    std::unique_lock lock(cache.mutex);
    cache.built.wait(lock, [&] { return !cache.building.contains(key); });
    if (auto found = cache.programs.find(key); found != cache.programs.end()) return found->second.get();
    cache.building.insert(key);
    ++cache.builds;
    lock.unlock();
    Program program;
    try {
        program = build(name, source, options);
    } catch (...) {
        lock.lock();
        cache.building.erase(key);
        cache.built.notify_all();
        throw;
    }
    lock.lock();
    cache.building.erase(key);
    const cl_program raw = program.get();
    cache.programs.emplace(key, std::move(program));
    cache.built.notify_all();
    return raw;
}

// Builds outside the cache's lock.
Program Runtime::build(const std::string& name, const std::string& source, const std::string& options) const {
    const std::string root = data_root();
    // Unquoted on purpose: PoCL passes quotes through into the path. data_root() has no spaces
    // in any layout PolyVox installs; POLYVOX_DATA_DIR with spaces is refused there.
    // Correctly rounded division and square root where the device offers them: the shared brush
    // geometry divides, and OpenCL 1.2 otherwise allows 2.5 ulp, which would let a voxel centre on
    // a brush's edge fall differently on the device than in the CPU reference.
    const std::string all_options =
        "-cl-std=CL1.2 -I " + root + "/include -I " + root + "/kernels " +
        (choice_.device.correctly_rounded_divide_sqrt ? "-cl-fp32-correctly-rounded-divide-sqrt " : "") +
        options;
    const char* text = source.c_str();
    const size_t length = source.size();
    cl_int status = CL_SUCCESS;
    Program program(clCreateProgramWithSource(context_.get(), 1, &text, &length, &status));
    PV_CHECK_CL_ERR("clCreateProgramWithSource", status);
    status = clBuildProgram(program.get(), 1, &choice_.device.device, all_options.c_str(), nullptr, nullptr);
    if (status != CL_SUCCESS) {
        const std::string log = build_log(program.get(), choice_.device.device);
        throw BuildError(name, log,
                         "clBuildProgram failed with " + error_name(status) + " for " + name + "\n" + log);
    }
    return program;
}

Kernel Runtime::kernel(cl_program program, const char* name) const {
    cl_int status = CL_SUCCESS;
    Kernel kernel(clCreateKernel(program, name, &status));
    PV_CHECK_CL_ERR((std::string("clCreateKernel(") + name + ")").c_str(), status);
    return kernel;
}

Buffer Runtime::buffer(size_t bytes, const char* what, cl_mem_flags flags) const {
    cl_int status = CL_SUCCESS;
    Buffer buffer(clCreateBuffer(context_.get(), flags, bytes, nullptr, &status));
    if (status != CL_SUCCESS)
        throw_cl_error(
            (std::string("clCreateBuffer(") + what + ", " + std::to_string(bytes) + " bytes)").c_str(),
            status, __FILE__, __LINE__);
    return buffer;
}

void Runtime::run(cl_kernel kernel, size_t global_size, const char* name) const {
    if (global_size == 0) return;
    // One fixed work-group size, and the global size rounded up to it (kernels ignore the extra
    // work items): PoCL compiles a kernel anew for every work-group size it sees, and letting the
    // driver pick one per global size would recompile on almost every launch.
    const size_t local = std::min<size_t>(kWorkGroupSize, choice_.device.max_work_group_size);
    const size_t global = (global_size + local - 1) / local * local;
    cl_int status = CL_SUCCESS;
    if (inject_count_ > 0 && (inject_kernels_ == ",," ||
                              inject_kernels_.find("," + std::string(name) + ",") != std::string::npos)) {
        --inject_count_;
        status = inject_code_;
    } else {
        status =
            clEnqueueNDRangeKernel(queue_.get(), kernel, 1, nullptr, &global, &local, 0, nullptr, nullptr);
    }
    if (status != CL_SUCCESS)
        throw_cl_error((std::string("clEnqueueNDRangeKernel(") + name + ")").c_str(), status, __FILE__,
                       __LINE__);
}

void Runtime::finish() const { PV_CHECK_CL(clFinish(queue_.get())); }

void Runtime::write(cl_mem buffer, size_t offset, size_t bytes, const void* data) const {
    if (bytes == 0) return;
    PV_CHECK_CL(
        clEnqueueWriteBuffer(queue_.get(), buffer, CL_TRUE, offset, bytes, data, 0, nullptr, nullptr));
}

void Runtime::read(cl_mem buffer, size_t offset, size_t bytes, void* data) const {
    if (bytes == 0) return;
    PV_CHECK_CL(clEnqueueReadBuffer(queue_.get(), buffer, CL_TRUE, offset, bytes, data, 0, nullptr, nullptr));
}

void Runtime::copy(cl_mem from, size_t from_offset, cl_mem to, size_t to_offset, size_t bytes) const {
    if (bytes == 0) return;
    PV_CHECK_CL(
        clEnqueueCopyBuffer(queue_.get(), from, to, from_offset, to_offset, bytes, 0, nullptr, nullptr));
}

void Runtime::zero(cl_mem buffer, size_t offset, size_t bytes) const {
    if (bytes == 0) return;
    const cl_uchar zero = 0;
    PV_CHECK_CL(
        clEnqueueFillBuffer(queue_.get(), buffer, &zero, sizeof zero, offset, bytes, 0, nullptr, nullptr));
}

}  // namespace pv::cl
