/*
 * tool_frontier.h — the Tool Executer's work lists and counters, shared by the host (which sizes
 * the buffers and reads the counters once, at the end of a segment) and the kernels.
 *
 *   pv_cube_ref (24 bytes): node index, level (0 = root), the cube's origin in leaf voxels, and
 *   flags. The cube at level l of an SVO of depth D is 2^(D - l) leaf voxels a side.
 *
 * Two lists of pv_cube_ref per segment:
 *   the level pool  the nodes the tool descends into, level after level: level l's entries are
 *                   [base(l), base(l) + count(l)), base(l) being the sum of the counts above it.
 *                   A level is complete before the next one runs, so every kernel finds its
 *                   range from the counters alone, and the host never waits between levels.
 *   the apply list  the nodes the tool's leaf function sets (from every level).
 * A parent decides each child (skip, apply or descend) and lists it once, so no node is asked
 * twice. An append past a list's capacity raises PV_STATUS_LIST_FULL; the counts go on growing,
 * so the host learns how large the lists must be, rolls back and runs the segment again.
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
    pv_u32 flags; /* PV_REF_* */
} pv_cube_ref;

/* The node was taken from the heap in this segment: its before-image is already in the journal,
 * so later writes need not save it again (and it has no children to free). */
#define PV_REF_FRESH 1u
/* ... and still as the heap left it, pv_empty_node(): nothing to read (a split's copies are fresh,
 * not clear). */
#define PV_REF_CLEAR 2u

/* What a tool's descend function answers for a node. */
#define PV_SKIP 0    /* the stroke does not change this node's cube               */
#define PV_APPLY 1   /* the tool's leaf function sets the whole cube's new state  */
#define PV_DESCEND 2 /* go into the children the stroke may change                */

/* A work list was too short for the segment (above PV_STATUS_JOURNAL_FULL: the most serious
 * status wins, and the host grows whatever overflowed before it runs the segment again). */
#define PV_STATUS_LIST_FULL 3u

/* Executer counters, one buffer of PV_EXECUTER_COUNTERS uints. */
#define PV_COUNTER_SHORTEST_SET 0             /* the shortest heap set after the segment */
#define PV_COUNTER_APPLY 1                    /* entries appended to the apply list */
#define PV_COUNTER_STATUS PV_OPERATION_STATUS /* PV_STATUS_* (journal.h, above) */
/* Journal entries reserved; past the journal's capacity means it overflowed. */
#define PV_COUNTER_JOURNAL PV_OPERATION_JOURNAL_COUNT
#define PV_COUNTER_LEVEL 4 /* + l: entries of level l in the level pool, l = 0..PV_MAX_DEPTH */
#define PV_EXECUTER_COUNTERS (PV_COUNTER_LEVEL + PV_MAX_DEPTH + 1)

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_cube_ref) == 24, "pv_cube_ref must be 24 bytes");
#endif

#endif /* POLYVOX_GPU_TOOL_FRONTIER_H */
