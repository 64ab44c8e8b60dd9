#include "bench_context.h"

#include <benchmark/benchmark.h>

#include "support/test_runtime.h"

namespace pv::bench {

cl::Runtime& runtime() {
    static bool named = false;
    cl::Runtime& rt = test::runtime();
    if (!named) {
        benchmark::AddCustomContext("cl_platform", rt.device().platform_name);
        benchmark::AddCustomContext("cl_device", rt.device().device_name);
        named = true;
    }
    return rt;
}

}  // namespace pv::bench
