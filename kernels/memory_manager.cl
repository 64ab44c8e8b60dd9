/*
 * memory_manager.cl — the Memory Manager (design 4.2.6): balancing the Heap Buffer's free lists,
 * measuring them, and culling detail when memory cannot grow.
 *
 *   mm_balance  one half-pass of tail swaps: heap set s sits at node t = s + 1 of a binary tree
 *               (children 2t and 2t + 1, i.e. sets 2s + 1 and 2s + 2; depth floor(log2 t)).
 *               Sets at depths of the given parity swap the part of their list after the middle
 *               link with their left child's, walk both middle links up to `walk` links toward
 *               the halfway points, then do the same with their right child. A pass is parity 0
 *               then parity 1. Within one launch each set is touched by exactly one work item:
 *               a parent's children are at the other parity and have no other parent.
 *   mm_reduce   per work group of PV_REDUCE_GROUP sets: minimum, maximum and total list length.
 *   mm_shortest the shortest list into one counter: the Tool Executer queues it at the end of a
 *               segment and reads it with the segment's other counters.
 *   mm_cull     frees the children of deepest-but-one nodes, keeping their summary (see below).
 *   mm_cull_aggregate  re-summarises the levels above a cull.
 */
#include "heap.clh"
#include "polyvox/gpu/heap_summary.h"
#include "tool_api.clh"
#define PV_AGGREGATE pv_default_aggregate
#include "aggregate.clh"

/* Swaps the links after a's middle with those after b's. The middle links stay where they were
 * (each keeps its head..middle run); an empty list keeps nothing and takes the other's tail,
 * with that tail's first link as its middle. 0 when the journal is full (nothing changed). */
PV_INLINE int pv_swap_tails(global pv_node* nodes, global pv_heap_set* a, global pv_heap_set* b,
                            pv_journal* j) {
    const uint a_tail = a->length ? nodes[a->middle].child[PV_LINK_TAILWARD] : PV_NONE;
    const uint b_tail = b->length ? nodes[b->middle].child[PV_LINK_TAILWARD] : PV_NONE;
    const uint a_after = a->length ? a->after_middle : 0u;
    const uint b_after = b->length ? b->after_middle : 0u;
    const uint a_kept = a->length - a_after; /* head..middle, 0 for an empty list */
    const uint b_kept = b->length - b_after;
    if (a_after == 0u && b_after == 0u) return 1;
    /* The four links this exchange rewrites. */
    if (a->length && !pv_journal_save(j, nodes, a->middle)) return 0;
    if (b->length && !pv_journal_save(j, nodes, b->middle)) return 0;
    if (a_tail != PV_NONE && !pv_journal_save(j, nodes, a_tail)) return 0;
    if (b_tail != PV_NONE && !pv_journal_save(j, nodes, b_tail)) return 0;

    if (a->length) {
        nodes[a->middle].child[PV_LINK_TAILWARD] = b_tail;
        if (b_tail != PV_NONE) nodes[b_tail].child[PV_LINK_HEADWARD] = a->middle;
        a->after_middle = b_after;
    } else if (b_tail != PV_NONE) {
        nodes[b_tail].child[PV_LINK_HEADWARD] = PV_NONE;
        a->head = b_tail;
        a->middle = b_tail;
        a->after_middle = b_after - 1u;
    }
    if (b->length) {
        nodes[b->middle].child[PV_LINK_TAILWARD] = a_tail;
        if (a_tail != PV_NONE) nodes[a_tail].child[PV_LINK_HEADWARD] = b->middle;
        b->after_middle = a_after;
    } else if (a_tail != PV_NONE) {
        nodes[a_tail].child[PV_LINK_HEADWARD] = PV_NONE;
        b->head = a_tail;
        b->middle = a_tail;
        b->after_middle = a_after - 1u;
    }
    a->length = a_kept + b_after;
    b->length = b_kept + a_after;
    if (a->length == 0u) {
        a->head = PV_NONE;
        a->middle = PV_NONE;
        a->after_middle = 0u;
    }
    if (b->length == 0u) {
        b->head = PV_NONE;
        b->middle = PV_NONE;
        b->after_middle = 0u;
    }
    return 1;
}

/* `journal` may be null (no journal): balancing outside a stroke is not undone. Inside one (the
 * Tool Executer balancing before a segment) it is part of the segment's transaction. */
kernel void mm_balance(global pv_node* nodes, global pv_heap_set* heap, uint sets, uint parity, uint walk,
                       global pv_journal_entry* journal, uint journal_capacity,
                       volatile global uint* counters) {
    const uint s = get_global_id(0);
    if (s >= sets || pv_operation_failed(counters)) return;
    pv_journal j = pv_operation_journal(journal, journal_capacity, counters);
    const uint t = s + 1u;
    const uint depth = 31u - clz(t);
    if ((depth & 1u) != parity) return;
    for (uint side = 0u; side < 2u; ++side) {
        const uint child = 2u * t + side - 1u;
        if (child >= sets) return;
        if (!pv_swap_tails(nodes, heap + s, heap + child, &j)) return;
        pv_heap_walk_middle(nodes, heap + s, walk);
        pv_heap_walk_middle(nodes, heap + child, walk);
    }
}

/* One summary per work group (a power of two, at most PV_REDUCE_GROUP_MAX sets); the host
 * combines the partial results. */
kernel void mm_reduce(global const pv_heap_set* heap, uint sets, global pv_heap_summary* partial) {
    local uint lo[PV_REDUCE_GROUP_MAX];
    local uint hi[PV_REDUCE_GROUP_MAX];
    local ulong sum[PV_REDUCE_GROUP_MAX];
    const uint s = get_global_id(0);
    const uint l = get_local_id(0);
    const uint length = s < sets ? heap[s].length : 0u;
    lo[l] = s < sets ? length : 0xFFFFFFFFu;
    hi[l] = length;
    sum[l] = length;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (uint stride = (uint)get_local_size(0) / 2u; stride > 0u; stride >>= 1) {
        if (l < stride) {
            lo[l] = min(lo[l], lo[l + stride]);
            hi[l] = max(hi[l], hi[l + stride]);
            sum[l] += sum[l + stride];
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    if (l == 0u) {
        partial[get_group_id(0)].min_length = lo[0];
        partial[get_group_id(0)].max_length = hi[0];
        partial[get_group_id(0)].total = sum[0];
    }
}

/* counters[index] must hold 0xFFFFFFFF before the launch. */
kernel void mm_shortest(global const pv_heap_set* heap, uint sets, volatile global uint* counters,
                        uint index) {
    const uint items = (uint)get_global_size(0);
    uint shortest = 0xFFFFFFFFu;
    for (uint s = (uint)get_global_id(0); s < sets; s += items) shortest = min(shortest, heap[s].length);
    if (shortest != 0xFFFFFFFFu) atomic_min(counters + index, shortest);
}

/* Lists the children of every node in `in` (all levels of the SVO are visited this way, level
 * by level, from the host). */
kernel void mm_expand(global const pv_node* nodes, global const uint* in, uint count, global uint* out,
                      volatile global uint* out_count) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    const pv_node node = nodes[in[i]];
    for (int c = 0; c < 8; ++c)
        if (node.child[c] != PV_NONE) out[atomic_inc(out_count)] = node.child[c];
}

/* A node just above the deepest level becomes a leaf with the summary it already holds: SOLID in
 * its colour and aggregated surface when at least half its cube was material, else EMPTY. Its
 * children (leaves) go back to work item g's heap set. */
kernel void mm_cull(global pv_node* nodes, global pv_heap_set* heap, global const uint* list, uint count,
                    uint items) {
    const uint g = get_global_id(0);
    if (g >= items) return;
    for (uint i = g; i < count; i += items) {
        const uint index = list[i];
        pv_node node = nodes[index];
        if (!pv_has_children(&node)) continue;
        for (int c = 0; c < 8; ++c)
            if (node.child[c] != PV_NONE) pv_heap_free(nodes, heap, g, node.child[c]);
        for (int c = 0; c < 8; ++c) node.child[c] = PV_NONE;
        if (node.attr[PV_ATTR_COVERAGE] * 2u >= PV_COVERAGE_FULL) {
            node.meta = PV_META_SOLID;
            node.attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
        } else {
            node = pv_empty_node();
        }
        nodes[index] = node;
    }
}

kernel void mm_cull_aggregate(global pv_node* nodes, global pv_heap_set* heap, global const uint* list,
                              uint count, uint items) {
    const uint g = get_global_id(0);
    if (g >= items) return;
    pv_journal none = pv_no_journal();
    for (uint i = g; i < count; i += items) {
        pv_node node = nodes[list[i]];
        if (pv_has_children(&node)) pv_aggregate_node(nodes, heap, g, list[i], 1, &none);
    }
}
