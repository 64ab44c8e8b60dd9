/*
 * stroke.h — one brush-stroke segment as the Tool Executer receives it (design 4.2.4), declared
 * once for C++ and OpenCL C. The host fills the "given" part and calls pv_stroke_prepare(),
 * which derives the rest, so kernels never repeat per-stroke work per voxel.
 *
 * Coordinates are the SVO's own voxel coordinates: an SVO of depth D spans [0, 2^D)^3 and leaf
 * voxel (i, j, k) has its centre at (i + 0.5, j + 0.5, k + 0.5).
 *
 *   offset  size  field
 *   0       16    p0[4]            segment start (xyz; w unused)
 *   16      16    p1[4]            segment end
 *   32      16    extent[4]        tip's full width, height, depth along its own x, y, z axes
 *   48      16    orientation[4]   unit quaternion (x, y, z, w), tip axes -> SVO axes
 *   64      16    colour[4]        RGBA, 0..1
 *   80      16    params[4]        tool-specific (see docs/tools.md)
 *   96      4     weight           trigger pressure 0..1 (clamped by pv_stroke_prepare)
 *   100     4     speed            voxels per second
 *   104     4     phase            PV_PHASE_*
 *   108     4     shape            PV_TIP_*
 *   112     4     root             node index of the SVO's root (filled by the executer)
 *   116     4     depth            the SVO's maximum depth D
 *   120     8     pad
 *   --- derived by pv_stroke_prepare ---
 *   128     48    to_tip[3][4]     rows of (R S)^-1: SVO vector -> tip unit-shape space
 *   176     16    a[4]             p0 in tip space
 *   192     16    ab[4]            p1 - p0 in tip space; ab[3] = |ab|^2
 *   208     16    bounds_min[4]    SVO-space box holding the swept tip
 *   224     16    bounds_max[4]
 *   240     16    scale[4]         effective half extents (x, y, z); scale[3] = smallest of them
 *   256           total
 */
#ifndef POLYVOX_GPU_STROKE_H
#define POLYVOX_GPU_STROKE_H

#include "polyvox/gpu/node_layout.h"
#include "polyvox/gpu/shared_c.h"

#define PV_PHASE_BEGIN 0u
#define PV_PHASE_MIDDLE 1u
#define PV_PHASE_END 2u

#define PV_TIP_ELLIPSOID 0u
#define PV_TIP_BOX 1u

typedef struct pv_stroke {
    float p0[4];
    float p1[4];
    float extent[4];
    float orientation[4];
    float colour[4];
    float params[4];
    float weight;
    float speed;
    pv_u32 phase;
    pv_u32 shape;
    pv_u32 root;
    pv_u32 depth;
    pv_u32 pad[2];
    float to_tip[3][4];
    float a[4];
    float ab[4];
    float bounds_min[4];
    float bounds_max[4];
    float scale[4];
} pv_stroke;

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_stroke) == 256, "pv_stroke must be 256 bytes");
PV_STATIC_ASSERT(offsetof(pv_stroke, weight) == 96, "weight at byte 96");
PV_STATIC_ASSERT(offsetof(pv_stroke, to_tip) == 128, "derived fields at byte 128");
PV_STATIC_ASSERT(offsetof(pv_stroke, scale) == 240, "scale at byte 240");
#endif

#endif /* POLYVOX_GPU_STROKE_H */
