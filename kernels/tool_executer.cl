/*
 * tool_executer.cl — the Tool Executer template (design 4.2.4). The host pastes one tool file
 * (kernels/tools/<name>.cl) at the marker below, with #line directives so compiler messages name
 * the tool's own file and line.
 *
 * One segment runs as:
 *   te_descend   once per level, root first: each frontier node asks the tool whether to skip,
 *                apply or descend; descending creates missing children (and splits collapsed
 *                SOLID nodes) from the work item's own heap set and lists them for the next level
 *   te_leaf      the tool's new state for every applied node, into a results buffer, so that
 *                tools reading neighbours see the tree as it was before the stroke
 *   te_commit    writes the results; a uniform (SOLID or EMPTY) result frees the node's subtree
 *   te_aggregate once per level, deepest first: parents summarise their children; eight identical
 *                childless SOLID children collapse into the parent, EMPTY childless children are freed
 *
 * Every kernel runs `items` work items (at most the number of heap sets); work item g handles
 * entries g, g + items, g + 2 items, ... and allocates and frees only through heap set
 * (g + set_base) mod sets, so each set has one user in every dispatch however large the
 * frontier. The host advances set_base from segment to segment, so that small strokes, whose
 * few work items would otherwise always drain the first sets, spread their use over all.
 *
 * A segment is a transaction: every node write is journalled first (journal.clh). When a set runs
 * dry or the journal is full, the work item raises the status and stops, and every later kernel
 * of the segment returns at once; the host replays the journal backwards, so the Voxel State is
 * byte for byte what it was before the segment.
 */
#include "heap.clh"
#include "tool_api.clh"

//@TOOL@

#define PV_AGGREGATE tool_aggregate
#include "aggregate.clh"

/* The journal of this segment: its count and status live in the executer's counters. */
#define PV_SEGMENT_JOURNAL pv_operation_journal(journal, journal_capacity, counters)
#define PV_SEGMENT_FAILED pv_operation_failed(counters)

PV_INLINE pv_cube pv_cube_of(const pv_cube_ref* e, uint depth) {
    pv_cube c;
    c.x = e->x;
    c.y = e->y;
    c.z = e->z;
    c.level = e->level;
    c.size = 1u << (depth - e->level);
    return c;
}

PV_INLINE pv_cube pv_child_cube(const pv_cube* parent, uint c) {
    pv_cube k;
    k.size = parent->size >> 1;
    k.level = parent->level + 1u;
    k.x = parent->x + ((c & 1u) ? k.size : 0u);
    k.y = parent->y + ((c & 2u) ? k.size : 0u);
    k.z = parent->z + ((c & 4u) ? k.size : 0u);
    return k;
}

/* A childless node stands for its whole cube; copies of it make eight children with the same state.
 * 0 when the set or the journal ran out (the caller raises the status and stops). */
PV_INLINE int pv_split(global pv_node* nodes, global pv_heap_set* heap, uint set, pv_node* node,
                       pv_journal* j) {
    uint made[8];
    for (int c = 0; c < 8; ++c) {
        made[c] = pv_heap_alloc_journalled(nodes, heap, set, j);
        if (made[c] == PV_NONE) return 0;
    }
    for (int c = 0; c < 8; ++c) {
        pv_node copy = *node;
        for (int k = 0; k < 8; ++k) copy.child[k] = PV_NONE;
        nodes[made[c]] = copy; /* fresh from the heap: its old bytes are already journalled */
        node->child[c] = made[c];
    }
    node->meta = PV_META_MIXED;
    return 1;
}

kernel void te_descend(global pv_node* nodes, global pv_heap_set* heap, global const pv_stroke* stroke,
                       global const pv_cube_ref* level_in, uint in_count, global uchar* decisions,
                       global pv_cube_ref* level_out, global pv_cube_ref* apply_list,
                       volatile global uint* counters, uint items, global pv_journal_entry* journal,
                       uint journal_capacity, uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    const pv_stroke s = *stroke;
    for (uint i = g; i < in_count; i += items) {
        const pv_cube_ref e = level_in[i];
        pv_node node = nodes[e.node];
        const pv_cube cube = pv_cube_of(&e, s.depth);
        int decision = tool_descend(&node, &cube, &s);
        if (decision == PV_DESCEND && e.level == s.depth) decision = PV_APPLY;
        decisions[i] = (uchar)decision;
        if (decision == PV_APPLY) {
            apply_list[atomic_inc(&counters[PV_COUNTER_APPLY])] = e;
            continue;
        }
        if (decision != PV_DESCEND) continue;
        if (!pv_journal_save(&j, nodes, e.node)) return;
        if (node.meta == PV_META_SOLID && !pv_has_children(&node) && !pv_split(nodes, heap, set, &node, &j)) {
            pv_raise(j.status, PV_STATUS_OUT_OF_NODES);
            return;
        }
        for (uint c = 0; c < 8u; ++c) {
            const pv_cube child_cube = pv_child_cube(&cube, c);
            uint child = node.child[c];
            pv_node state = child == PV_NONE ? pv_empty_node() : nodes[child];
            if (tool_descend(&state, &child_cube, &s) == PV_SKIP) continue;
            if (child == PV_NONE) {
                child = pv_heap_alloc_journalled(nodes, heap, set, &j);
                if (child == PV_NONE) {
                    pv_raise(j.status, PV_STATUS_OUT_OF_NODES);
                    nodes[e.node] = node; /* keep what was attached reachable until the rollback */
                    return;
                }
                node.child[c] = child;
            }
            pv_cube_ref next;
            next.node = child;
            next.level = child_cube.level;
            next.x = child_cube.x;
            next.y = child_cube.y;
            next.z = child_cube.z;
            level_out[atomic_inc(&counters[PV_COUNTER_NEXT_LEVEL])] = next;
        }
        nodes[e.node] = node;
    }
}

kernel void te_leaf(global const pv_node* nodes, global const pv_stroke* stroke,
                    global const pv_cube_ref* apply_list, uint count, global pv_node* results, uint items,
                    volatile global const uint* counters) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const pv_stroke s = *stroke;
    pv_tree tree;
    tree.nodes = nodes;
    tree.root = s.root;
    tree.depth = s.depth;
    for (uint i = g; i < count; i += items) {
        const pv_cube_ref e = apply_list[i];
        const pv_node node = nodes[e.node];
        const pv_cube cube = pv_cube_of(&e, s.depth);
        pv_node result = tool_leaf(&node, &cube, &s, &tree);
        /* The executer, not the tool, owns structure (te_commit) and keeps coverage true to meta. */
        if (result.meta == PV_META_SOLID) result.attr[PV_ATTR_COVERAGE] = PV_COVERAGE_FULL;
        if (result.meta == PV_META_EMPTY) result = pv_empty_node();
        for (int c = 0; c < 8; ++c) result.child[c] = node.child[c];
        results[i] = result;
    }
}

/* Frees every node below `node` into heap set `set` (depth-first, bounded by the SVO's depth);
 * `node` itself must already be journalled. 0 when the journal filled up on the way. */
PV_INLINE int pv_free_subtree(global pv_node* nodes, global pv_heap_set* heap, uint set, uint node,
                              pv_journal* j) {
    uint stack[8 * PV_MAX_DEPTH + 8];
    int top = 0;
    for (int c = 0; c < 8; ++c)
        if (nodes[node].child[c] != PV_NONE) stack[top++] = nodes[node].child[c];
    while (top > 0) {
        const uint n = stack[--top];
        for (int c = 0; c < 8; ++c)
            if (nodes[n].child[c] != PV_NONE) stack[top++] = nodes[n].child[c];
        if (!pv_heap_free_journalled(nodes, heap, set, n, j)) return 0;
    }
    for (int c = 0; c < 8; ++c) nodes[node].child[c] = PV_NONE;
    return 1;
}

kernel void te_commit(global pv_node* nodes, global pv_heap_set* heap, global const pv_cube_ref* apply_list,
                      uint count, global const pv_node* results, uint items, volatile global uint* counters,
                      global pv_journal_entry* journal, uint journal_capacity, uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    for (uint i = g; i < count; i += items) {
        const uint index = apply_list[i].node;
        pv_node result = results[i];
        if (!pv_journal_save(&j, nodes, index)) return;
        if (result.meta != PV_META_MIXED) {
            if (!pv_free_subtree(nodes, heap, set, index, &j)) return;
            for (int c = 0; c < 8; ++c) result.child[c] = PV_NONE;
        }
        nodes[index] = result;
    }
}

kernel void te_aggregate(global pv_node* nodes, global pv_heap_set* heap,
                         global const pv_cube_ref* level_list, uint count, global const uchar* decisions,
                         uint items, volatile global uint* counters, global pv_journal_entry* journal,
                         uint journal_capacity, uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    for (uint i = g; i < count; i += items) {
        if (decisions[i] != PV_DESCEND) continue;
        if (!pv_aggregate_node(nodes, heap, set, level_list[i].node, &j)) return;
    }
}
