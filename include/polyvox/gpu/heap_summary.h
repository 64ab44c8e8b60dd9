/*
 * heap_summary.h — what the Memory Manager's reduction returns for a group of heap sets
 * (design 4.2.6): the shortest and longest free list and the total of their lengths.
 */
#ifndef POLYVOX_GPU_HEAP_SUMMARY_H
#define POLYVOX_GPU_HEAP_SUMMARY_H

#include "polyvox/gpu/node_layout.h"

#ifdef __OPENCL_VERSION__
typedef ulong pv_u64;
#else
typedef uint64_t pv_u64;
#endif

typedef struct pv_heap_summary {
    pv_u32 min_length;
    pv_u32 max_length;
    pv_u64 total;
} pv_heap_summary;

/* The reduction's work groups hold at most this many sets (the host launches groups of 64). */
#define PV_REDUCE_GROUP_MAX 64

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_heap_summary) == 16, "pv_heap_summary must be 16 bytes");
#endif

#endif /* POLYVOX_GPU_HEAP_SUMMARY_H */
