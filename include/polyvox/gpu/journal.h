/*
 * journal.h — the record of what one stroke segment overwrote, shared by the kernels that write
 * it and the host that replays it (docs/memory.md, "Strokes are transactions").
 *
 * Before a kernel writes a node for the first time in an operation it appends the node's index
 * and its previous 48 bytes. Replaying the entries from last to first puts every node back byte
 * for byte (a node written twice has two entries; the earlier one, replayed last, wins). The Heap
 * Buffer entries a segment may change are saved beside the journal by the host.
 *
 *   pv_journal_entry (52 bytes): node index, then the node as it was. An index of PV_NONE is a
 *   hole (a slot reserved but not used) and is skipped.
 */
#ifndef POLYVOX_GPU_JOURNAL_H
#define POLYVOX_GPU_JOURNAL_H

#include "polyvox/gpu/node_layout.h"

typedef struct pv_journal_entry {
    pv_u32 node;
    pv_node before;
} pv_journal_entry;

/* How an operation on the Voxel State ended (one uint the kernels raise with atomic_max, so the
 * most serious wins when several work items fail differently). */
#define PV_STATUS_OK 0u
#define PV_STATUS_OUT_OF_NODES 1u /* a heap set ran dry: the host rolls back and needs memory  */
#define PV_STATUS_JOURNAL_FULL 2u /* the journal had no room: the host rolls back, grows it, retries */

/* An operation that journals keeps its status and the journal's count in two uints of a
 * counters buffer, at these indices (the Tool Executer's counters, tool_frontier.h). */
#define PV_OPERATION_STATUS 2
#define PV_OPERATION_JOURNAL_COUNT 3

/* Dirty pages: the renderer's copy of the Data Buffer is refreshed in pages of 2^8 nodes. */
#define PV_DIRTY_PAGE_SHIFT 8u

#ifndef __OPENCL_VERSION__
PV_STATIC_ASSERT(sizeof(pv_journal_entry) == 52, "pv_journal_entry must be 52 bytes");
#endif

#endif /* POLYVOX_GPU_JOURNAL_H */
