/*
 * node_layout.h — the Voxel State's memory layout, declared once for C++ and OpenCL C.
 *
 * The kernels include this file with `-I include`; the host includes it through
 * <polyvox/gpu/node_layout.h>. Everything here is plain data with offsets, never pointers,
 * so the same bytes mean the same thing on both sides (design document 4.1).
 *
 * Sections:
 *   1. Portability shims (C++ / OpenCL C)
 *   2. Constants: "no child", meta values, format version
 *   3. pv_node       — one 48-byte node of the Data Buffer
 *   4. pv_heap_set   — one 16-byte free-list descriptor of the Heap Buffer
 *   5. Field offsets, checked by static_assert here and by a kernel test
 */
#ifndef POLYVOX_GPU_NODE_LAYOUT_H
#define POLYVOX_GPU_NODE_LAYOUT_H

/* ---- 1. Portability shims ------------------------------------------------------------- */
#ifdef __OPENCL_VERSION__
typedef uchar pv_u8;
typedef uint pv_u32;
#define PV_STATIC_ASSERT(cond, msg)
#else
#include <stddef.h>
#include <stdint.h>
typedef uint8_t pv_u8;
typedef uint32_t pv_u32;
#ifdef __cplusplus
#define PV_STATIC_ASSERT(cond, msg) static_assert(cond, msg)
#else
#define PV_STATIC_ASSERT(cond, msg) _Static_assert(cond, msg)
#endif
#endif

/* ---- 2. Constants --------------------------------------------------------------------- */

/* A child index with this value means "no child"; also the "empty list" link of the heap. */
#define PV_NONE 0xFFFFFFFFu

/* Saved files depend on this layout: bump it whenever a byte below changes meaning. */
#define PV_FORMAT_VERSION 1u

/* SVO depths: an SVO of depth D spans 2^D leaf voxels a side; 2^20 keeps every voxel
 * coordinate exact in a float. */
#define PV_MIN_DEPTH 1u
#define PV_MAX_DEPTH 20u
#define PV_DEFAULT_DEPTH 10u

/* Meta (byte 0) says how a node's attributes are to be read. See docs/voxel-format.md. */
#define PV_META_EMPTY 0u  /* no material anywhere in the node's cube                    */
#define PV_META_SOLID 1u  /* the whole cube is material of one colour (leaf or collapsed) */
#define PV_META_MIXED 2u  /* some material: children hold the detail, attributes the summary */
#define PV_META_FREE 255u /* on a free list of the Heap Buffer; children 0/1 are list links */

/* Free-list links reuse two child slots of a free node. */
#define PV_LINK_HEADWARD 0 /* child 0: toward the list's head (PV_NONE at the head) */
#define PV_LINK_TAILWARD 1 /* child 1: toward the list's tail (PV_NONE at the tail) */

/* Attribute slots (bytes 4..15). */
#define PV_ATTR_COLOUR 0   /* RGBA8, R in the lowest byte                               */
#define PV_ATTR_COVERAGE 1 /* fraction of the cube that is material, 0..65535 = 0..1    */
#define PV_ATTR_TOOL 2     /* free for tools (e.g. a material id); 0 by default         */

#define PV_COVERAGE_FULL 65535u

/* ---- 3. pv_node: 48 bytes (design document, figure 1) ---------------------------------
 *
 *   byte  0      meta            1 byte
 *   bytes 1..3   surface         3 bytes: normal (octahedral, 2 x 8 bits) + plane offset (s8)
 *   bytes 4..7   attribute 0     4 bytes
 *   bytes 8..11  attribute 1     4 bytes
 *   bytes 12..15 attribute 2     4 bytes
 *   bytes 16..47 child 0..7      8 x 4 bytes, indices into the Data Buffer, PV_NONE = none
 *
 * Child c covers the octant with x = c & 1, y = (c >> 1) & 1, z = (c >> 2) & 1.
 */
typedef struct pv_node {
    pv_u8 meta;
    pv_u8 surface[3];
    pv_u32 attr[3];
    pv_u32 child[8];
} pv_node;

/* ---- 4. pv_heap_set: 16 bytes (design document 4.1.4, figure 2) -----------------------
 *
 *   bytes 0..3   head          index of the first free node, PV_NONE when the list is empty
 *   bytes 4..7   middle        index of a link near the middle of the list
 *   bytes 8..11  length        number of links in the list
 *   bytes 12..15 after_middle  number of links after `middle` (toward the tail)
 */
typedef struct pv_heap_set {
    pv_u32 head;
    pv_u32 middle;
    pv_u32 length;
    pv_u32 after_middle;
} pv_heap_set;

/* ---- 5. Offsets ------------------------------------------------------------------------ */
#define PV_NODE_SIZE 48
#define PV_NODE_OFFSET_META 0
#define PV_NODE_OFFSET_SURFACE 1
#define PV_NODE_OFFSET_ATTR 4
#define PV_NODE_OFFSET_CHILD 16
#define PV_HEAP_SET_SIZE 16

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_node) == PV_NODE_SIZE, "pv_node must be 48 bytes");
PV_STATIC_ASSERT(offsetof(pv_node, meta) == PV_NODE_OFFSET_META, "meta at byte 0");
PV_STATIC_ASSERT(offsetof(pv_node, surface) == PV_NODE_OFFSET_SURFACE, "surface at byte 1");
PV_STATIC_ASSERT(offsetof(pv_node, attr) == PV_NODE_OFFSET_ATTR, "attributes at byte 4");
PV_STATIC_ASSERT(offsetof(pv_node, child) == PV_NODE_OFFSET_CHILD, "children at byte 16");
PV_STATIC_ASSERT(sizeof(pv_heap_set) == PV_HEAP_SET_SIZE, "pv_heap_set must be 16 bytes");
PV_STATIC_ASSERT(offsetof(pv_heap_set, after_middle) == 12, "after_middle at byte 12");
#endif

#endif /* POLYVOX_GPU_NODE_LAYOUT_H */
