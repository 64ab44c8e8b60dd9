/*
 * tool_frontier.h — the Tool Executer's per-level work lists, shared by the host (which sizes
 * the buffers) and the kernels.
 *
 *   pv_cube_ref (20 bytes): node index, level (0 = root), and the cube's origin in leaf voxels.
 *   The cube at level l of an SVO of depth D is 2^(D - l) leaf voxels a side.
 */
#ifndef POLYVOX_GPU_TOOL_FRONTIER_H
#define POLYVOX_GPU_TOOL_FRONTIER_H

#include "polyvox/gpu/journal.h"
#include "polyvox/gpu/node_layout.h"

typedef struct pv_cube_ref {
    pv_u32 node;
    pv_u32 level;
    pv_u32 x;
    pv_u32 y;
    pv_u32 z;
} pv_cube_ref;

/* What a tool's descend function answers for a node (kept in one byte per frontier entry). */
#define PV_SKIP 0    /* the stroke does not change this node's cube               */
#define PV_APPLY 1   /* the tool's leaf function sets the whole cube's new state  */
#define PV_DESCEND 2 /* go into the children the stroke may change                */

/* Executer counters, one buffer of PV_COUNTER_COUNT uints. */
#define PV_COUNTER_NEXT_LEVEL 0               /* entries appended to the next level's list */
#define PV_COUNTER_APPLY 1                    /* entries appended to the apply list */
#define PV_COUNTER_STATUS PV_OPERATION_STATUS /* PV_STATUS_* (journal.h) */
/* Journal entries reserved; past the journal's capacity means it overflowed. */
#define PV_COUNTER_JOURNAL PV_OPERATION_JOURNAL_COUNT
#define PV_COUNTER_COUNT 4

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_cube_ref) == 20, "pv_cube_ref must be 20 bytes");
#endif

#endif /* POLYVOX_GPU_TOOL_FRONTIER_H */
