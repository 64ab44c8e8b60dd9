/*
 * surface.h — how a node's surface bytes and colour attribute are encoded (docs/voxel-format.md).
 *
 * Surface (bytes 1..3 of a node):
 *   byte 1, 2  the outward unit normal, octahedral-mapped to [-1, 1]^2 and stored as 1..255
 *              (value v means (v - 128) / 127)
 *   byte 3     the surface's offset from the voxel centre along the normal, in voxels, as a
 *              signed byte: offset = (s8) / 127 * PV_SURFACE_RANGE
 *   0, 0, 0    "no surface": the voxel is interior (or empty)
 * Colour (attribute 0): RGBA8 with R in the lowest byte.
 */
#ifndef POLYVOX_GPU_SURFACE_H
#define POLYVOX_GPU_SURFACE_H

#include "polyvox/gpu/node_layout.h"
#include "polyvox/gpu/shared_c.h"

#define PV_SURFACE_RANGE 1.0f

PV_INLINE pv_u8 pv_unorm_to_u8_signed(float v) { /* [-1, 1] -> 1..255 */
    const float c = PV_FMIN(PV_FMAX(v, -1.0f), 1.0f);
    return (pv_u8)(int)PV_FLOOR(c * 127.0f + 128.5f);
}

PV_INLINE float pv_u8_signed_to_unorm(pv_u8 v) { return ((float)v - 128.0f) / 127.0f; }

/* Encodes a unit normal and an offset (voxels) into surface bytes. */
PV_INLINE void pv_surface_encode(const float n[3], float offset, pv_u8 out[3]) {
    const float l1 = PV_FABS(n[0]) + PV_FABS(n[1]) + PV_FABS(n[2]);
    if (!(l1 > 0.0f)) { /* no direction: no surface */
        out[0] = out[1] = out[2] = 0;
        return;
    }
    float ox = l1 > 0.0f ? n[0] / l1 : 0.0f, oy = l1 > 0.0f ? n[1] / l1 : 0.0f;
    if (l1 > 0.0f && n[2] < 0.0f) {
        const float fx = (1.0f - PV_FABS(oy)) * (ox >= 0.0f ? 1.0f : -1.0f);
        const float fy = (1.0f - PV_FABS(ox)) * (oy >= 0.0f ? 1.0f : -1.0f);
        ox = fx;
        oy = fy;
    }
    out[0] = pv_unorm_to_u8_signed(ox);
    out[1] = pv_unorm_to_u8_signed(oy);
    const float o = PV_FMIN(PV_FMAX(offset / PV_SURFACE_RANGE, -1.0f), 1.0f);
    out[2] = (pv_u8)(signed char)(int)PV_FLOOR(o * 127.0f + 0.5f);
}

PV_INLINE int pv_surface_present(const pv_u8 s[3]) { return s[0] != 0 || s[1] != 0 || s[2] != 0; }

/* Decodes surface bytes; returns 0 (and a zero normal) for "no surface". */
PV_INLINE int pv_surface_decode(const pv_u8 s[3], float n[3], float* offset) {
    if (!pv_surface_present(s)) {
        n[0] = n[1] = n[2] = 0.0f;
        *offset = 0.0f;
        return 0;
    }
    float x = pv_u8_signed_to_unorm(s[0]), y = pv_u8_signed_to_unorm(s[1]);
    float z = 1.0f - PV_FABS(x) - PV_FABS(y);
    if (z < 0.0f) {
        const float fx = (1.0f - PV_FABS(y)) * (x >= 0.0f ? 1.0f : -1.0f);
        const float fy = (1.0f - PV_FABS(x)) * (y >= 0.0f ? 1.0f : -1.0f);
        x = fx;
        y = fy;
    }
    const float len = PV_SQRT(x * x + y * y + z * z);
    n[0] = x / len;
    n[1] = y / len;
    n[2] = z / len;
    *offset = (float)(signed char)s[2] / 127.0f * PV_SURFACE_RANGE;
    return 1;
}

PV_INLINE pv_u32 pv_pack_rgba8(const float c[4]) {
    pv_u32 out = 0u;
    for (int k = 0; k < 4; ++k) {
        const float v = PV_FMIN(PV_FMAX(c[k], 0.0f), 1.0f);
        out |= ((pv_u32)(int)PV_FLOOR(v * 255.0f + 0.5f)) << (8 * k);
    }
    return out;
}

PV_INLINE float pv_rgba8_channel(pv_u32 rgba, int k) { return (float)((rgba >> (8 * k)) & 0xFFu) / 255.0f; }

/* Per channel: old + (new - old) * w, rounded to the nearest 8-bit step. */
PV_INLINE pv_u32 pv_blend_rgba8(pv_u32 old_rgba, pv_u32 new_rgba, float w) {
    pv_u32 out = 0u;
    for (int k = 0; k < 4; ++k) {
        const float a = (float)((old_rgba >> (8 * k)) & 0xFFu), b = (float)((new_rgba >> (8 * k)) & 0xFFu);
        out |= ((pv_u32)(int)PV_FLOOR(a + (b - a) * w + 0.5f)) << (8 * k);
    }
    return out;
}

#endif /* POLYVOX_GPU_SURFACE_H */
