/*
 * journal.cl — undoing a segment and telling readers what it changed.
 *
 *   journal_rollback   replays entries [0, count) from last to first: one work item, because two
 *                      entries may name the same node and the earlier must land last. Rollbacks
 *                      are rare (a set ran dry, the journal filled, a kernel failed).
 *   journal_mark_pages marks the dirty page (PV_DIRTY_PAGE_SHIFT) of every journalled node.
 *   journal_write_images writes whole node images in place and marks their pages: undo and redo
 *                      of a stroke (node_images.h). Each node appears once, so one work item
 *                      per image.
 */
#include "polyvox/gpu/journal.h"

kernel void journal_rollback(global pv_node* nodes, global const pv_journal_entry* entries, uint count) {
    if (get_global_id(0) != 0) return;
    for (uint i = count; i-- > 0u;)
        if (entries[i].node != PV_NONE) nodes[entries[i].node] = entries[i].before; /* PV_NONE: a hole */
}

kernel void journal_mark_pages(global const pv_journal_entry* entries, uint count, global uchar* pages) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    if (entries[i].node != PV_NONE) pages[entries[i].node >> PV_DIRTY_PAGE_SHIFT] = 1;
}

kernel void journal_write_images(global pv_node* nodes, global const pv_journal_entry* images, uint count,
                                 global uchar* pages) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    nodes[images[i].node] = images[i].before;
    pages[images[i].node >> PV_DIRTY_PAGE_SHIFT] = 1;
}
