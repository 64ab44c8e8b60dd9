// cl_runtime.h — the one OpenCL context, queue and program cache that Yggdrasil runs on.
#pragma once

#include <CL/cl.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "polyvox/cl/cl_check.h"
#include "polyvox/cl/cl_device.h"
#include "polyvox/cl/cl_handle.h"
#include "polyvox/core/build_error.h"
#include "polyvox/core/data_root.h"

namespace pv::cl {

class Runtime {
public:
    explicit Runtime(DeviceChoice choice);
    // Lists devices and chooses one (see choose_device); preference empty means the environment's.
    static Runtime create(std::string_view preference = {});

    cl_context context() const { return context_.get(); }
    cl_command_queue queue() const { return queue_.get(); }
    const DeviceInfo& device() const { return choice_.device; }
    const std::string& choice_reason() const { return choice_.reason; }

    // kernels/<relative_path>, built once per process per option string.
    cl_program program_from_file(const std::string& relative_path, const std::string& options = "");
    // Source text under a name (used in errors and as the cache key together with the text).
    // Safe to call from several threads (a background thread builds the tools ahead of their
    // first use): a program being built by one caller is waited for, not built twice.
    cl_program program_from_source(const std::string& name, const std::string& source,
                                   const std::string& options = "");

    // How many programs this Runtime has compiled (cache misses), for tests of the cache.
    uint64_t builds() const {
        std::lock_guard lock(programs_->mutex);
        return programs_->builds;
    }

    Kernel kernel(cl_program program, const char* name) const;
    Buffer buffer(size_t bytes, const char* what, cl_mem_flags flags = CL_MEM_READ_WRITE) const;

    // One-dimensional launch of at least `global_size` work items, in groups of kWorkGroupSize:
    // every kernel must ignore work items at or past the size it was asked for. Global 0 is a
    // no-op. The kernel's name goes into any error.
    void run(cl_kernel kernel, size_t global_size, const char* name) const;
    // Fault injection, for tests of what a device error does to a session: the next `count`
    // launches of the kernels named in `kernels` (comma-separated; empty: any) fail with `code`,
    // as a failed clEnqueueNDRangeKernel would.
    void inject_launch_failures(std::string kernels, uint32_t count, cl_int code) const {
        inject_kernels_ = "," + std::move(kernels) + ",", inject_count_ = count, inject_code_ = code;
    }
    static constexpr size_t kWorkGroupSize = 64;
    void finish() const;

    void write(cl_mem buffer, size_t offset, size_t bytes, const void* data) const;
    void read(cl_mem buffer, size_t offset, size_t bytes, void* data) const;
    // Device-side copy and zero fill, queued (not waited for).
    void copy(cl_mem from, size_t from_offset, cl_mem to, size_t to_offset, size_t bytes) const;
    void zero(cl_mem buffer, size_t offset, size_t bytes) const;

private:
    DeviceChoice choice_;
    Context context_;
    Queue queue_;
    // Behind a pointer so that the Runtime stays movable.
    struct ProgramCache {
        std::mutex mutex;
        std::condition_variable built;
        std::map<std::string, Program> programs;
        std::set<std::string> building;
        uint64_t builds = 0;
    };
    std::unique_ptr<ProgramCache> programs_ = std::make_unique<ProgramCache>();
    Program build(const std::string& name, const std::string& source, const std::string& options) const;
    mutable std::string inject_kernels_;
    mutable uint32_t inject_count_ = 0;
    mutable cl_int inject_code_ = CL_SUCCESS;
};

// Sets every argument of a kernel in order; a failure names the argument's position.
namespace detail {
inline void set_arg(cl_kernel kernel, cl_uint index, const Buffer& buffer) {
    cl_mem raw = buffer.get();
    PV_CHECK_CL(clSetKernelArg(kernel, index, sizeof(cl_mem), &raw));
}
template <typename T>
void set_arg(cl_kernel kernel, cl_uint index, const T& value) {
    PV_CHECK_CL(clSetKernelArg(kernel, index, sizeof(T), &value));
}
}  // namespace detail

template <typename... Args>
void set_args(cl_kernel kernel, const Args&... args) {
    cl_uint index = 0;
    (detail::set_arg(kernel, index++, args), ...);
}

}  // namespace pv::cl
