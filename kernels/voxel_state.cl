/*
 * voxel_state.cl — setting up the Heap Buffer and creating and deleting SVOs.
 *
 * Kernels:
 *   heap_init_nodes — threads nodes [first, first + count) into `sets` balanced free lists
 *   heap_init_sets  — writes each set's head, middle link, length and links after the middle
 *   heap_append_runs — after heap_init_nodes threaded grown nodes, puts each set's run in front
 *                      of that set's list (Data Buffer growth)
 *   svo_create      — allocates the root of a new SVO into a Head Buffer slot (one work item)
 *   svo_delete      — frees an SVO's whole subtree and clears its slot (one work item)
 *   nodes_gather    — copies the nodes at a list of indices into a packed array (for history)
 */
#include "heap.clh"

/* Set s owns the contiguous run [start(s), start(s) + length(s)) of the threaded range; the first
 * `count % sets` sets get one node more, so lengths differ by at most one. */
PV_INLINE uint pv_init_length(uint set, uint count, uint sets) {
    return count / sets + (set < count % sets ? 1u : 0u);
}
PV_INLINE uint pv_init_start(uint set, uint count, uint sets) {
    return set * (count / sets) + min(set, count % sets);
}

kernel void heap_init_nodes(global pv_node* nodes, uint first, uint count, uint sets) {
    const uint offset = get_global_id(0);
    if (offset >= count) return;
    const uint base = count / sets;
    const uint extra = count % sets;
    const uint long_run = extra * (base + 1u);
    uint set, position;
    if (offset < long_run) {
        set = offset / (base + 1u);
        position = offset % (base + 1u);
    } else {
        set = extra + (offset - long_run) / base;
        position = (offset - long_run) % base;
    }
    const uint length = pv_init_length(set, count, sets);
    const uint index = first + offset;
    global pv_node* node = nodes + index;
    pv_node_clear(node);
    node->meta = PV_META_FREE;
    node->child[PV_LINK_HEADWARD] = position == 0u ? PV_NONE : index - 1u;
    node->child[PV_LINK_TAILWARD] = position + 1u == length ? PV_NONE : index + 1u;
}

kernel void heap_init_sets(global pv_heap_set* heap, uint first, uint count, uint sets) {
    const uint set = get_global_id(0);
    if (set >= sets) return;
    const uint length = pv_init_length(set, count, sets);
    global pv_heap_set* s = heap + set;
    s->length = length;
    if (length == 0u) {
        s->head = PV_NONE;
        s->middle = PV_NONE;
        s->after_middle = 0u;
        return;
    }
    const uint head = first + pv_init_start(set, count, sets);
    const uint before = (length - 1u) / 2u;
    s->head = head;
    s->middle = head + before;
    s->after_middle = length - 1u - before;
}

kernel void heap_append_runs(global pv_node* nodes, global pv_heap_set* heap, uint first, uint count,
                             uint sets) {
    const uint set = get_global_id(0);
    if (set >= sets) return;
    const uint run = pv_init_length(set, count, sets);
    if (run == 0u) return;
    const uint run_first = first + pv_init_start(set, count, sets);
    const uint run_last = run_first + run - 1u;
    global pv_heap_set* s = heap + set;
    const uint old_length = s->length;
    nodes[run_last].child[PV_LINK_TAILWARD] = s->head;
    if (old_length) nodes[s->head].child[PV_LINK_HEADWARD] = run_last;
    s->head = run_first;
    s->length = run + old_length;
    const uint target = (s->length - 1u) / 2u;
    if (target < run) {
        /* The halfway point is inside the run, whose links are consecutive indices. */
        s->middle = run_first + target;
        s->after_middle = s->length - 1u - target;
    } else {
        /* The old middle keeps its links after it and is now `run` links further from the head. */
        pv_heap_walk_middle(nodes, s, PV_HEAP_WALK);
    }
}

/* A single work item: it is the only user of the heap in this dispatch, so it may take from the
 * longest set rather than always set 0. status[0]: 0 = created, 1 = no free node. */
kernel void svo_create(global pv_node* nodes, global pv_heap_set* heap, global uint* heads, uint slot,
                       uint sets, global uint* status) {
    if (get_global_id(0) != 0) return;
    uint best = 0u;
    for (uint s = 1u; s < sets; ++s)
        if (heap[s].length > heap[best].length) best = s;
    const uint root = pv_heap_alloc(nodes, heap, best);
    if (root == PV_NONE) {
        status[0] = 1u;
        return;
    }
    heads[slot] = root;
    status[0] = 0u;
}

/* Depth-first with an explicit stack. Freed nodes are dealt round-robin over the sets so that a
 * large deletion leaves the lists balanced. A single work item is the only heap user here.
 * status[0]: 0 = done, 2 = the stack overflowed (the tree is deeper than PV_DELETE_STACK allows;
 * nothing is freed past that point, and the subtree is left attached for the caller to report). */
#define PV_DELETE_STACK 512
kernel void svo_delete(global pv_node* nodes, global pv_heap_set* heap, global uint* heads, uint slot,
                       uint sets, global uint* status) {
    if (get_global_id(0) != 0) return;
    uint stack[PV_DELETE_STACK];
    int top = 0;
    const uint root = heads[slot];
    status[0] = 0u;
    if (root == PV_NONE) return;
    stack[top++] = root;
    uint next_set = 0u;
    while (top > 0) {
        const uint node = stack[--top];
        for (int c = 0; c < 8; ++c) {
            const uint child = nodes[node].child[c];
            if (child == PV_NONE) continue;
            if (top == PV_DELETE_STACK) {
                status[0] = 2u;
                return;
            }
            stack[top++] = child;
        }
        pv_heap_free(nodes, heap, next_set, node);
        next_set = next_set + 1u == sets ? 0u : next_set + 1u;
    }
    heads[slot] = PV_NONE;
}

kernel void nodes_gather(global const pv_node* nodes, global const uint* indices, uint count,
                         global pv_node* out) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    out[i] = nodes[indices[i]];
}
