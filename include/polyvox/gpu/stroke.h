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
 *   48      16    orientation      pv_quat (named x, y, z, w), tip axes -> SVO axes
 *   64      16    colour[4]        RGBA, 0..1
 *   80      16    params[4]        tool-specific (see docs/tools.md)
 *   96      4     weight           trigger pressure 0..1 (clamped by pv_stroke_prepare)
 *   100     4     speed            voxels per second
 *   104     4     phase            PV_PHASE_* (bookkeeping for undo; the geometry ignores it)
 *   108     4     shape            PV_TIP_*
 *   112     4     root             node index of the SVO's root (filled by the executer)
 *   116     4     depth            the SVO's maximum depth D
 *   120     8     pad
 *   --- derived by pv_stroke_prepare ---
 *   128     48    axes[3][4]       row r: tip axis r as a unit SVO vector (row r of R^T), and in
 *                                  [r][3] 1 / scale[r] (0 for a tip of size 0)
 *   176     16    ab_unit[4]       p1 - p0 in the tip's unit-shape space; [3] = its squared length
 *   192     16    ab_axes[4]       p1 - p0 along the tip's axes, in voxels (not scaled); [3] = 0
 *   208     16    bounds_min[4]    SVO-space box holding the swept tip
 *   224     16    bounds_max[4]
 *   240     16    scale[4]         effective half extents (x, y, z); scale[3] = smallest of them
 *   256           total
 *
 * Quaternions: a pv_quat has named fields and is never indexed. In C++ it is made from a glm::quat
 * only by pv::to_pv_quat below (glm::quat's constructor takes (w, x, y, z) while its memory holds
 * x, y, z, w, so neither an index nor a memcpy is safe). docs/conventions.md lists every order.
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

/* A unit quaternion; the rotation maps v to v + 2 w (q x v) + 2 q x (q x v), q = (x, y, z). */
typedef struct pv_quat {
    float x, y, z, w;
} pv_quat;

typedef struct pv_stroke {
    float p0[4];
    float p1[4];
    float extent[4];
    pv_quat orientation;
    float colour[4];
    float params[4];
    float weight;
    float speed;
    pv_u32 phase;
    pv_u32 shape;
    pv_u32 root;
    pv_u32 depth;
    pv_u32 pad[2];
    float axes[3][4];
    float ab_unit[4];
    float ab_axes[4];
    float bounds_min[4];
    float bounds_max[4];
    float scale[4];
} pv_stroke;

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_quat) == 16, "pv_quat must be 16 bytes");
PV_STATIC_ASSERT(offsetof(pv_quat, x) == 0 && offsetof(pv_quat, w) == 12, "pv_quat is x, y, z, w");
PV_STATIC_ASSERT(sizeof(pv_stroke) == 256, "pv_stroke must be 256 bytes");
PV_STATIC_ASSERT(offsetof(pv_stroke, orientation) == 48, "orientation at byte 48");
PV_STATIC_ASSERT(offsetof(pv_stroke, weight) == 96, "weight at byte 96");
PV_STATIC_ASSERT(offsetof(pv_stroke, axes) == 128, "derived fields at byte 128");
PV_STATIC_ASSERT(offsetof(pv_stroke, scale) == 240, "scale at byte 240");
#endif

#ifdef __cplusplus
#include <glm/gtc/quaternion.hpp>

namespace pv {

/* The one conversion between glm::quat and pv_quat: field by field, by name. */
inline pv_quat to_pv_quat(const glm::quat& q) {
    pv_quat out;
    out.x = q.x;
    out.y = q.y;
    out.z = q.z;
    out.w = q.w;
    return out;
}

inline glm::quat to_glm_quat(const pv_quat& q) {
    glm::quat out;
    out.x = q.x;
    out.y = q.y;
    out.z = q.z;
    out.w = q.w;
    return out;
}

}  // namespace pv
#endif

#endif /* POLYVOX_GPU_STROKE_H */
