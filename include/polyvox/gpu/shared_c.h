/*
 * shared_c.h — the small dialect that lets one header compile as C++ and as OpenCL C.
 * Included by every header under include/polyvox/gpu/.
 */
#ifndef POLYVOX_GPU_SHARED_C_H
#define POLYVOX_GPU_SHARED_C_H

#ifdef __OPENCL_VERSION__
/* One rounding per operation on both sides, so the kernels and the CPU reference agree on which
 * voxel centres lie inside a brush to the last bit. */
#pragma OPENCL FP_CONTRACT OFF
#define PV_INLINE static inline
#define PV_SQRT sqrt
#define PV_FABS fabs
#define PV_FMIN fmin
#define PV_FMAX fmax
#define PV_FLOOR floor
#define PV_ISFINITE isfinite
#else
#include <math.h>
#define PV_INLINE static inline
#define PV_SQRT sqrtf
#define PV_FABS fabsf
#define PV_FMIN fminf
#define PV_FMAX fmaxf
#define PV_FLOOR floorf
#define PV_ISFINITE isfinite
#endif

#endif /* POLYVOX_GPU_SHARED_C_H */
