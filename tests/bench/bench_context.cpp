#include "bench_context.h"

#include <benchmark/benchmark.h>

#include "support/test_runtime.h"

namespace pv::bench {

void name_device(const cl::Runtime& rt) {
    static bool named = false;
    if (!named) {
        benchmark::AddCustomContext("cl_platform", rt.device().platform_name);
        benchmark::AddCustomContext("cl_device", rt.device().device_name);
        named = true;
    }
}

cl::Runtime& runtime() {
    cl::Runtime& rt = test::runtime();
    name_device(rt);
    return rt;
}

}  // namespace pv::bench
