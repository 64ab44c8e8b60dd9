// cl_handle.h — owning wrappers for OpenCL objects, so an exception never leaks a buffer.
#pragma once

#include <CL/cl.h>

#include <utility>

namespace pv::cl {

template <typename T, cl_int (*Release)(T)>
class Handle {
public:
    Handle() = default;
    explicit Handle(T raw) : raw_(raw) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : raw_(std::exchange(other.raw_, nullptr)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            raw_ = std::exchange(other.raw_, nullptr);
        }
        return *this;
    }
    ~Handle() { reset(); }

    T get() const { return raw_; }
    explicit operator bool() const { return raw_ != nullptr; }
    void reset() {
        // Release errors at teardown have no one left to tell; the object is gone either way.
        if (raw_) Release(raw_);
        raw_ = nullptr;
    }

private:
    T raw_ = nullptr;
};

using Context = Handle<cl_context, clReleaseContext>;
using Queue = Handle<cl_command_queue, clReleaseCommandQueue>;
using Program = Handle<cl_program, clReleaseProgram>;
using Kernel = Handle<cl_kernel, clReleaseKernel>;
using Buffer = Handle<cl_mem, clReleaseMemObject>;

}  // namespace pv::cl
