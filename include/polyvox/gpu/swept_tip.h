/*
 * swept_tip.h — the brush tip swept along a stroke segment, as geometry shared by the kernels and
 * the CPU reference (one implementation, so both agree on every voxel).
 *
 * The tip is an ellipsoid or a box with half extents S, rotated by R, centred on p(t) = p0 + t (p1 - p0).
 * Mapping a point by (R S)^-1 turns the tip into the unit ball (or the cube [-1, 1]^3), and the
 * swept tip into the set of points within distance 1 (ellipsoid) or Chebyshev distance 1 (box)
 * of the mapped segment. Both swept shapes are convex, so a cube whose eight corners are inside
 * is inside. A point on the surface is inside (see "The inside rule" below, docs/tools.md).
 *
 * Functions:
 *   pv_stroke_prepare        derive axes, ab_unit, ab_axes, bounds and scale from the given fields
 *   pv_swept_contains        is an SVO-space point inside the swept tip?
 *   pv_swept_contains_cube   is a whole cube inside? (all corners)
 *   pv_swept_may_touch       may a cube (grown by a margin) meet the swept tip? (conservative)
 *   pv_swept_surface         approximate signed distance (voxels, < 0 inside) and outward normal
 */
#ifndef POLYVOX_GPU_SWEPT_TIP_H
#define POLYVOX_GPU_SWEPT_TIP_H

#include "polyvox/gpu/stroke.h"

/* pv_stroke_prepare results */
#define PV_STROKE_OK 0
#define PV_STROKE_NOT_FINITE 1     /* a NaN or infinite coordinate, extent, quaternion or weight */
#define PV_STROKE_BAD_EXTENT 2     /* an extent <= 0 */
#define PV_STROKE_BAD_QUATERNION 3 /* a quaternion too far from unit length (|q| outside 0.5..2) */
#define PV_STROKE_BAD_SHAPE 4
#define PV_STROKE_BAD_DEPTH 5

PV_INLINE float pv_clampf(float v, float lo, float hi) { return PV_FMIN(PV_FMAX(v, lo), hi); }

/* Point (x, y, z) relative to p0, along the tip's axes, in voxels (rotated, not scaled). */
PV_INLINE void pv_to_axes(const pv_stroke* s, float x, float y, float z, float v[3]) {
    const float dx = x - s->p0[0], dy = y - s->p0[1], dz = z - s->p0[2];
    for (int r = 0; r < 3; ++r) v[r] = s->axes[r][0] * dx + s->axes[r][1] * dy + s->axes[r][2] * dz;
}

/* The same point in the tip's unit-shape space. */
PV_INLINE void pv_to_unit(const pv_stroke* s, const float v[3], float u[3]) {
    for (int r = 0; r < 3; ++r) u[r] = v[r] * s->axes[r][3];
}

/* The segment parameter of the point of the mapped segment nearest to u (unit-shape space). The
 * ends are decided by comparison, without a division, so a point at or beyond an end gets t = 0
 * or t = 1 exactly. */
PV_INLINE float pv_nearest_t(const pv_stroke* s, const float u[3]) {
    if (s->ab_unit[3] <= 0.0f) return 0.0f;
    const float along = u[0] * s->ab_unit[0] + u[1] * s->ab_unit[1] + u[2] * s->ab_unit[2];
    if (along <= 0.0f) return 0.0f;
    if (along >= s->ab_unit[3]) return 1.0f;
    return pv_clampf(along / s->ab_unit[3], 0.0f, 1.0f);
}

/*
 * The inside rule, one for every tip, every segment and every piece of a split segment: a point
 * is inside when some t in [0, 1] puts it within the tip centred at p(t), boundary included (a
 * voxel centre on the tip's surface is inside). It is evaluated along the tip's axes in voxels,
 * against the half extents, so that whenever the coordinates, extents and rotation are exact in
 * binary (an axis-aligned tip on dyadic positions) the ties are decided exactly: the faces and
 * caps at both ends of a segment hold the same voxels as a dab's.
 */

/* Box: per axis, the t with |v - t d| <= h form [(a - h) / D, (a + h) / D] (a = v sign d,
 * D = |d|); the point is inside when these and [0, 1] meet. Compared by cross-multiplying, never
 * dividing, so exact inputs give exact answers. */
PV_INLINE int pv_box_contains_axes_point(const pv_stroke* s, const float v[3]) {
    float num_lo[3], num_hi[3], den[3];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
        const float d = s->ab_axes[k], h = s->scale[k];
        if (d == 0.0f) {
            if (PV_FABS(v[k]) > h) return 0;
            continue;
        }
        const float a = d < 0.0f ? -v[k] : v[k];
        num_lo[n] = a - h;
        num_hi[n] = a + h;
        den[n] = PV_FABS(d);
        if (num_lo[n] > den[n] || num_hi[n] < 0.0f) return 0; /* misses [0, 1] */
        ++n;
    }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (i != j && num_lo[i] * den[j] > num_hi[j] * den[i]) return 0;
    return 1;
}

/* Ellipsoid: the nearest point of the segment in unit-shape space, then |g| <= 1. g is taken in
 * voxels before it is scaled, so at the ends (t exactly 0 or 1) an end cap is as exact as a dab. */
PV_INLINE int pv_ellipsoid_contains_axes_point(const pv_stroke* s, const float v[3]) {
    float u[3];
    pv_to_unit(s, v, u);
    const float t = pv_nearest_t(s, u);
    float sum = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const float g = (v[k] - t * s->ab_axes[k]) * s->axes[k][3];
        sum += g * g;
    }
    return sum <= 1.0f;
}

PV_INLINE int pv_swept_contains(const pv_stroke* s, float x, float y, float z) {
    if (!(s->scale[3] > 0.0f)) return 0; /* weight 0: the tip has no size */
    float v[3];
    pv_to_axes(s, x, y, z, v);
    if (s->shape == PV_TIP_BOX) return pv_box_contains_axes_point(s, v);
    return pv_ellipsoid_contains_axes_point(s, v);
}

PV_INLINE int pv_swept_contains_cube(const pv_stroke* s, float x0, float y0, float z0, float size) {
    for (int c = 0; c < 8; ++c)
        if (!pv_swept_contains(s, x0 + ((c & 1) ? size : 0.0f), y0 + ((c & 2) ? size : 0.0f),
                               z0 + ((c & 4) ? size : 0.0f)))
            return 0;
    return 1;
}

/* Conservative: 0 only when no point of the cube [x0, x0 + size)^3 grown by `margin` can be inside. */
PV_INLINE int pv_swept_may_touch(const pv_stroke* s, float x0, float y0, float z0, float size, float margin) {
    if (!(s->scale[3] > 0.0f)) return 0;
    if (x0 - margin > s->bounds_max[0] || x0 + size + margin < s->bounds_min[0]) return 0;
    if (y0 - margin > s->bounds_max[1] || y0 + size + margin < s->bounds_min[1]) return 0;
    if (z0 - margin > s->bounds_max[2] || z0 + size + margin < s->bounds_min[2]) return 0;
    const float half_size = 0.5f * size;
    float v[3], u[3];
    pv_to_axes(s, x0 + half_size, y0 + half_size, z0 + half_size, v);
    pv_to_unit(s, v, u);
    const float t = pv_nearest_t(s, u);
    const float gx = u[0] - t * s->ab_unit[0], gy = u[1] - t * s->ab_unit[1], gz = u[2] - t * s->ab_unit[2];
    /* The cube grown by the margin on every axis lies within radius (half + margin) sqrt(3) of its
     * centre; (R S)^-1 stretches lengths by at most 1 / smallest half extent. The box tip lies
     * within radius sqrt(3) in tip space. */
    const float reach =
        (half_size + margin) * 1.7320508f / s->scale[3] + (s->shape == PV_TIP_BOX ? 1.7320508f : 1.0f);
    return gx * gx + gy * gy + gz * gz <= reach * reach * 1.0001f;
}

/* Approximate signed distance from (x, y, z) to the swept tip's surface, in voxels (< 0 inside),
 * and the outward unit normal there. Returns 0 where the normal is undefined (on the tip's axis). */
PV_INLINE int pv_swept_surface(const pv_stroke* s, float x, float y, float z, float* distance,
                               float normal[3]) {
    if (!(s->scale[3] > 0.0f)) { /* weight 0: no tip, so no surface */
        *distance = 1e30f;
        normal[0] = normal[1] = normal[2] = 0.0f;
        return 0;
    }
    float v[3], u[3];
    pv_to_axes(s, x, y, z, v);
    pv_to_unit(s, v, u);
    const float t = pv_nearest_t(s, u);
    float g[3] = {u[0] - t * s->ab_unit[0], u[1] - t * s->ab_unit[1], u[2] - t * s->ab_unit[2]};
    float grad[3];
    float tip_distance;
    if (s->shape == PV_TIP_BOX) {
        float q[3], outside = 0.0f, inside = -1e30f;
        int axis = 0;
        for (int k = 0; k < 3; ++k) {
            q[k] = PV_FABS(g[k]) - 1.0f;
            outside += PV_FMAX(q[k], 0.0f) * PV_FMAX(q[k], 0.0f);
            if (q[k] > inside) {
                inside = q[k];
                axis = k;
            }
        }
        if (outside > 0.0f) {
            const float len = PV_SQRT(outside);
            tip_distance = len;
            for (int k = 0; k < 3; ++k) grad[k] = (g[k] < 0.0f ? -1.0f : 1.0f) * PV_FMAX(q[k], 0.0f) / len;
        } else {
            tip_distance = inside;
            for (int k = 0; k < 3; ++k) grad[k] = 0.0f;
            grad[axis] = g[axis] < 0.0f ? -1.0f : 1.0f;
        }
    } else {
        const float r = PV_SQRT(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        if (r <= 1e-6f) {
            *distance = -s->scale[3];
            normal[0] = normal[1] = normal[2] = 0.0f;
            return 0;
        }
        tip_distance = r - 1.0f;
        for (int k = 0; k < 3; ++k) grad[k] = g[k] / r;
    }
    /* Gradient in SVO space is (S^-1 R^T)^T grad; its length converts tip-space distance to voxels. */
    float n[3];
    for (int c = 0; c < 3; ++c)
        n[c] = s->axes[0][c] * s->axes[0][3] * grad[0] + s->axes[1][c] * s->axes[1][3] * grad[1] +
               s->axes[2][c] * s->axes[2][3] * grad[2];
    const float len = PV_SQRT(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len <= 0.0f) {
        *distance = 0.0f;
        normal[0] = normal[1] = normal[2] = 0.0f;
        return 0;
    }
    for (int c = 0; c < 3; ++c) normal[c] = n[c] / len;
    *distance = tip_distance / len;
    return 1;
}

/* Rotation matrix of a unit quaternion: column c is the image of axis c. */
PV_INLINE void pv_quat_matrix(const pv_quat* q, float m[3][3]) {
    const float x = q->x, y = q->y, z = q->z, w = q->w;
    m[0][0] = 1.0f - 2.0f * (y * y + z * z);
    m[0][1] = 2.0f * (x * y - z * w);
    m[0][2] = 2.0f * (x * z + y * w);
    m[1][0] = 2.0f * (x * y + z * w);
    m[1][1] = 1.0f - 2.0f * (x * x + z * z);
    m[1][2] = 2.0f * (y * z - x * w);
    m[2][0] = 2.0f * (x * z - y * w);
    m[2][1] = 2.0f * (y * z + x * w);
    m[2][2] = 1.0f - 2.0f * (x * x + y * y);
}

/* Validates the given fields and derives the rest. Clamps weight to 0..1 and normalises the
 * quaternion (documented in docs/tools.md). `weight_scales_tip`: the tip's extents are multiplied
 * by the weight (add, remove); otherwise the weight is left for the tool to use as strength. */
PV_INLINE int pv_stroke_prepare(pv_stroke* s, int weight_scales_tip) {
    for (int k = 0; k < 4; ++k) {
        if (!PV_ISFINITE(s->p0[k]) || !PV_ISFINITE(s->p1[k]) || !PV_ISFINITE(s->extent[k]) ||
            !PV_ISFINITE(s->colour[k]) || !PV_ISFINITE(s->params[k]))
            return PV_STROKE_NOT_FINITE;
    }
    pv_quat* q = &s->orientation;
    if (!PV_ISFINITE(q->x) || !PV_ISFINITE(q->y) || !PV_ISFINITE(q->z) || !PV_ISFINITE(q->w))
        return PV_STROKE_NOT_FINITE;
    if (!PV_ISFINITE(s->weight) || !PV_ISFINITE(s->speed)) return PV_STROKE_NOT_FINITE;
    if (!(s->extent[0] > 0.0f) || !(s->extent[1] > 0.0f) || !(s->extent[2] > 0.0f))
        return PV_STROKE_BAD_EXTENT;
    if (s->shape != PV_TIP_ELLIPSOID && s->shape != PV_TIP_BOX) return PV_STROKE_BAD_SHAPE;
    if (s->depth < PV_MIN_DEPTH || s->depth > PV_MAX_DEPTH) return PV_STROKE_BAD_DEPTH;
    const float qq = q->x * q->x + q->y * q->y + q->z * q->z + q->w * q->w;
    if (!(qq >= 0.25f && qq <= 4.0f)) return PV_STROKE_BAD_QUATERNION;
    const float qn = PV_SQRT(qq);
    q->x /= qn;
    q->y /= qn;
    q->z /= qn;
    q->w /= qn;
    s->weight = pv_clampf(s->weight, 0.0f, 1.0f);
    for (int k = 0; k < 4; ++k) s->colour[k] = pv_clampf(s->colour[k], 0.0f, 1.0f);

    const float w = weight_scales_tip ? s->weight : 1.0f;
    for (int k = 0; k < 3; ++k) s->scale[k] = 0.5f * s->extent[k] * w;
    s->scale[3] = PV_FMIN(s->scale[0], PV_FMIN(s->scale[1], s->scale[2]));

    float m[3][3];
    pv_quat_matrix(&s->orientation, m);
    /* (R S)^-1 = S^-1 R^T, kept as R^T (row r is column r of R) and 1 / S. A weight of zero leaves
     * a tip of size zero: 1 / S is zeroed and bounds are empty, so nothing changes. */
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) s->axes[r][c] = m[c][r];
        s->axes[r][3] = s->scale[r] > 0.0f ? 1.0f / s->scale[r] : 0.0f;
    }
    float d[3] = {s->p1[0] - s->p0[0], s->p1[1] - s->p0[1], s->p1[2] - s->p0[2]};
    for (int r = 0; r < 3; ++r) {
        s->ab_axes[r] = s->axes[r][0] * d[0] + s->axes[r][1] * d[1] + s->axes[r][2] * d[2];
        s->ab_unit[r] = s->ab_axes[r] * s->axes[r][3];
    }
    s->ab_axes[3] = 0.0f;
    s->ab_unit[3] =
        s->ab_unit[0] * s->ab_unit[0] + s->ab_unit[1] * s->ab_unit[1] + s->ab_unit[2] * s->ab_unit[2];

    for (int i = 0; i < 3; ++i) {
        float reach = 0.0f;
        for (int j = 0; j < 3; ++j) {
            const float mij = m[i][j] * s->scale[j];
            reach += s->shape == PV_TIP_BOX ? PV_FABS(mij) : mij * mij;
        }
        if (s->shape != PV_TIP_BOX) reach = PV_SQRT(reach);
        s->bounds_min[i] = PV_FMIN(s->p0[i], s->p1[i]) - reach;
        s->bounds_max[i] = PV_FMAX(s->p0[i], s->p1[i]) + reach;
    }
    s->bounds_min[3] = s->bounds_max[3] = 0.0f;
    if (s->scale[3] <= 0.0f) {
        /* An empty tip: bounds that no cube meets. */
        for (int i = 0; i < 3; ++i) {
            s->bounds_min[i] = 1.0f;
            s->bounds_max[i] = -1.0f;
        }
    }
    return PV_STROKE_OK;
}

#endif /* POLYVOX_GPU_SWEPT_TIP_H */
