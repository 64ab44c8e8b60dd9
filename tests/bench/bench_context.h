// bench_context.h — names the OpenCL device in every benchmark's JSON context (scripts/bench).
#pragma once

#include "polyvox/cl/cl_runtime.h"

namespace pv::bench {
// The shared runtime, after recording cl_platform and cl_device as benchmark context.
cl::Runtime& runtime();
// Records `rt`'s cl_platform and cl_device as benchmark context (for a runtime made elsewhere,
// e.g. a PaintingSession's); the first runtime named wins.
void name_device(const cl::Runtime& rt);
}  // namespace pv::bench
