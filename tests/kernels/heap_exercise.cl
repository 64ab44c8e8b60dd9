/*
 * Test kernels that build and tear down subtrees with heap.clh, one heap set per work item.
 *
 * attach_children: work item g gives node parents[g] `fanout` new children (slots 0..fanout-1),
 *   allocated from set g, and lists them in children[g * fanout + i] (PV_NONE where allocation
 *   failed). allocated[g] counts the successes; a set running dry stops that work item cleanly.
 * detach_children: work item g frees every child of node parents[g] into set g; the children
 *   must be leaves.
 */
#include "heap.clh"

kernel void attach_children(global pv_node* nodes, global pv_heap_set* heap, global const uint* parents,
                            uint count, uint fanout, global uint* children, global uint* allocated) {
    const uint g = get_global_id(0);
    if (g >= count) return;
    uint made = 0u;
    for (uint i = 0u; i < fanout; ++i) {
        const uint child = pv_heap_alloc(nodes, heap, g);
        children[g * fanout + i] = child;
        if (child == PV_NONE) continue;
        nodes[child].meta = PV_META_SOLID;
        nodes[child].attr[PV_ATTR_COLOUR] = parents[g] * 8u + i;
        nodes[parents[g]].child[i] = child;
        nodes[parents[g]].meta = PV_META_MIXED;
        ++made;
    }
    allocated[g] = made;
}

kernel void detach_children(global pv_node* nodes, global pv_heap_set* heap, global const uint* parents,
                            uint count) {
    const uint g = get_global_id(0);
    if (g >= count) return;
    global pv_node* parent = nodes + parents[g];
    for (int c = 0; c < 8; ++c) {
        const uint child = parent->child[c];
        if (child == PV_NONE) continue;
        parent->child[c] = PV_NONE;
        pv_heap_free(nodes, heap, g, child);
    }
    parent->meta = PV_META_EMPTY;
}
