/*
 * tool_executer.cl — the Tool Executer template (design 4.2.4). The host pastes one tool file
 * (kernels/tools/<name>.cl) at the marker below, with #line directives so compiler messages name
 * the tool's own file and line.
 *
 * One segment is queued whole, with no wait on the host until its end:
 *   te_descend   once per level, root first, over the nodes the tool descends into at that level
 *                (tool_frontier.h): missing children are created (and collapsed SOLID nodes split)
 *                from the work item's own heap set; each child is asked once (tool_descend) and
 *                listed for the next level or for the apply list
 *   te_leaf      the tool's new state for every applied node, into a results buffer, so that
 *                tools reading neighbours see the tree as it was before the stroke
 *   te_commit    writes the results; a uniform (SOLID or EMPTY) result frees the node's subtree
 *   te_aggregate once per level, deepest first: parents summarise their children; eight identical
 *                childless SOLID children collapse into the parent, EMPTY childless children are freed
 *
 * Every kernel runs `items` work items (the number of heap sets: the most any level can use) and
 * finds its list's length in the counters; work item g handles its share of the entries
 * (PV_FOR_ENTRIES) and allocates and frees only through heap set (g + set_base) mod sets, so each
 * set has one user in every dispatch however large the frontier. A level with fewer entries than
 * work items leaves the rest idle. The host advances set_base from segment to segment, so that
 * small strokes, whose few busy work items would otherwise always drain the same sets, spread
 * their use over all.
 *
 * A segment is a transaction: every node write is journalled first (journal.clh). When a set runs
 * dry, the journal is full or a list is, the work item raises the status and stops, and every
 * later kernel of the segment returns at once; the host replays the journal backwards, so the
 * Voxel State is byte for byte what it was before the segment.
 */
#include "heap.clh"
#include "tool_api.clh"

//@TOOL@

#define PV_AGGREGATE tool_aggregate
#include "aggregate.clh"

/* The entries work item g of `items` takes from a list of `count`. A GPU runs neighbouring work
 * items side by side, so they take neighbouring entries (g, g + items, ...). A CPU device runs a
 * work group's items one after another on one core, so there (`contiguous`, set by the host)
 * each takes one contiguous run, an even share, and reads the lists and the nodes in the order
 * they were written instead of one entry in every `items`. */
typedef struct pv_share {
    uint first, end, step;
} pv_share;

PV_INLINE pv_share pv_share_of(uint g, uint items, uint count, uint contiguous) {
    pv_share sh;
    if (contiguous) {
        sh.first = (uint)(((ulong)g * count) / items);
        sh.end = (uint)(((ulong)g + 1u) * count / items);
        sh.step = 1u;
    } else {
        sh.first = g;
        sh.end = count;
        sh.step = items;
    }
    return sh;
}

#define PV_FOR_ENTRIES(i, share) for (uint i = (share).first; i < (share).end; i += (share).step)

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

PV_INLINE pv_cube_ref pv_ref_of(uint node, const pv_cube* cube, uint flags) {
    pv_cube_ref r;
    r.node = node;
    r.level = cube->level;
    r.x = cube->x;
    r.y = cube->y;
    r.z = cube->z;
    r.flags = flags;
    return r;
}

PV_INLINE uint pv_child_flags(uint fresh, uint clear, uint c) {
    return (((fresh >> c) & 1u) ? PV_REF_FRESH : 0u) | (((clear >> c) & 1u) ? PV_REF_CLEAR : 0u);
}

/* Where level `level` starts in the pool: the levels above it, which are complete. */
PV_INLINE uint pv_level_base(volatile global const uint* counters, uint level) {
    uint base = 0u;
    for (uint l = 0u; l < level; ++l) base += counters[PV_COUNTER_LEVEL + l];
    return base;
}

/* Reserves `n` slots of a list with one atomic (not one per entry: on a CPU device the shared
 * counter's cache line is what each atomic pays for). PV_NONE, with the status raised, when they
 * do not fit; the count still grows, so the host learns the size the list needs. */
PV_INLINE uint pv_list_reserve(volatile global uint* count, uint n, uint base, uint capacity,
                               volatile global uint* counters) {
    const uint at = base + atomic_add(count, n);
    if (at > capacity || capacity - at < n) {
        pv_raise(counters + PV_COUNTER_STATUS, PV_STATUS_LIST_FULL);
        return PV_NONE;
    }
    return at;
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
                       global pv_cube_ref* pool, uint pool_capacity, global pv_cube_ref* apply_list,
                       uint apply_capacity, volatile global uint* counters, uint level, uint items,
                       global pv_journal_entry* journal, uint journal_capacity, uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const pv_stroke s = *stroke;
    /* The root is the one node no parent decided about: level 0 asks the tool itself. */
    const uint count = level == 0u ? 1u : counters[PV_COUNTER_LEVEL + level];
    /* Strided even on a CPU: neighbouring entries have alike numbers of children, and contiguous
     * runs would draw unevenly on the heap sets. */
    const pv_share share = pv_share_of(g, items, count, 0u);
    if (share.first >= share.end) return;
    const uint base = level == 0u ? 0u : pv_level_base(counters, level);
    const uint next_base = base + count;
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    PV_FOR_ENTRIES(i, share) {
        pv_cube_ref e;
        if (level == 0u) {
            pv_cube root_cube;
            root_cube.x = root_cube.y = root_cube.z = 0u;
            root_cube.level = 0u;
            root_cube.size = 1u << s.depth;
            e = pv_ref_of(s.root, &root_cube, 0u);
            pv_node root = nodes[s.root];
            const int decision = tool_descend(&root, &root_cube, &s);
            counters[PV_COUNTER_LEVEL] = decision == PV_DESCEND ? 1u : 0u;
            if (decision == PV_APPLY) {
                const uint at =
                    pv_list_reserve(counters + PV_COUNTER_APPLY, 1u, 0u, apply_capacity, counters);
                if (at != PV_NONE) apply_list[at] = e;
            }
            if (decision != PV_DESCEND) return;
            pool[0] = e; /* for te_aggregate (the host never makes a list empty) */
        } else {
            e = pool[base + i];
        }
        pv_node node = (e.flags & PV_REF_CLEAR) ? pv_empty_node() : nodes[e.node];
        const pv_cube cube = pv_cube_of(&e, s.depth);
        if (!(e.flags & PV_REF_FRESH) && !pv_journal_save(&j, nodes, e.node)) return;
        /* Bit c: child c was taken from the heap in this segment (fresh), and is still empty (clear). */
        uint fresh = 0u, clear = 0u;
        if (node.meta == PV_META_SOLID && !pv_has_children(&node)) {
            if (!pv_split(nodes, heap, set, &node, &j)) {
                pv_raise(j.status, PV_STATUS_OUT_OF_NODES);
                return;
            }
            fresh = 0xFFu;
        }
        /* Children at the deepest level are applied whatever the tool answers but skip. */
        const int children_are_leaves = cube.level + 1u >= s.depth;
        uint descend = 0u, apply = 0u; /* bit c: child c is listed there */
        for (uint c = 0; c < 8u; ++c) {
            const pv_cube child_cube = pv_child_cube(&cube, c);
            uint child = node.child[c];
            /* A new child is empty: exactly what pv_heap_alloc leaves in it. */
            pv_node state = child == PV_NONE ? pv_empty_node() : nodes[child];
            const int decision = tool_descend(&state, &child_cube, &s);
            if (decision == PV_SKIP) continue;
            if (child == PV_NONE) {
                child = pv_heap_alloc_journalled(nodes, heap, set, &j);
                if (child == PV_NONE) {
                    pv_raise(j.status, PV_STATUS_OUT_OF_NODES);
                    nodes[e.node] = node; /* keep what was attached reachable until the rollback */
                    return;
                }
                node.child[c] = child;
                fresh |= 1u << c;
                clear |= 1u << c;
            }
            if (decision == PV_DESCEND && !children_are_leaves)
                descend |= 1u << c;
            else
                apply |= 1u << c;
        }
        nodes[e.node] = node;
        if (descend) {
            uint at = pv_list_reserve(counters + PV_COUNTER_LEVEL + level + 1u, popcount(descend), next_base,
                                      pool_capacity, counters);
            if (at == PV_NONE) return;
            for (uint c = 0; c < 8u; ++c) {
                if (!(descend & (1u << c))) continue;
                const pv_cube child_cube = pv_child_cube(&cube, c);
                pool[at++] = pv_ref_of(node.child[c], &child_cube, pv_child_flags(fresh, clear, c));
            }
        }
        if (apply) {
            uint at =
                pv_list_reserve(counters + PV_COUNTER_APPLY, popcount(apply), 0u, apply_capacity, counters);
            if (at == PV_NONE) return;
            for (uint c = 0; c < 8u; ++c) {
                if (!(apply & (1u << c))) continue;
                const pv_cube child_cube = pv_child_cube(&cube, c);
                apply_list[at++] = pv_ref_of(node.child[c], &child_cube, pv_child_flags(fresh, clear, c));
            }
        }
    }
}

kernel void te_leaf(global const pv_node* nodes, global const pv_stroke* stroke,
                    global const pv_cube_ref* apply_list, global pv_node* results, uint items,
                    uint contiguous, volatile global const uint* counters) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint count = counters[PV_COUNTER_APPLY];
    const pv_stroke s = *stroke;
    pv_tree tree;
    tree.nodes = nodes;
    tree.root = s.root;
    tree.depth = s.depth;
    const pv_share share = pv_share_of(g, items, count, contiguous);
    PV_FOR_ENTRIES(i, share) {
        const pv_cube_ref e = apply_list[i];
        const pv_node node = (e.flags & PV_REF_CLEAR) ? pv_empty_node() : nodes[e.node];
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
                      global const pv_node* results, uint items, uint contiguous,
                      volatile global uint* counters, global pv_journal_entry* journal, uint journal_capacity,
                      uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint count = counters[PV_COUNTER_APPLY];
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    const pv_share share = pv_share_of(g, items, count, contiguous);
    PV_FOR_ENTRIES(i, share) {
        const pv_cube_ref e = apply_list[i];
        pv_node result = results[i];
        if (!(e.flags & PV_REF_FRESH)) { /* a fresh node is journalled and childless already */
            if (!pv_journal_save(&j, nodes, e.node)) return;
            if (result.meta != PV_META_MIXED && !pv_free_subtree(nodes, heap, set, e.node, &j)) return;
        }
        if (result.meta != PV_META_MIXED)
            for (int c = 0; c < 8; ++c) result.child[c] = PV_NONE;
        nodes[e.node] = result;
    }
}

/* Every entry of a level's list was descended into: re-summarise it from its children. te_descend
 * saved each (or it was fresh), so its own before-image is in the journal already. */
kernel void te_aggregate(global pv_node* nodes, global pv_heap_set* heap, global const pv_cube_ref* pool,
                         uint level, uint items, uint contiguous, volatile global uint* counters,
                         global pv_journal_entry* journal, uint journal_capacity, uint set_base, uint sets) {
    const uint g = get_global_id(0);
    if (g >= items || PV_SEGMENT_FAILED) return;
    const uint count = counters[PV_COUNTER_LEVEL + level];
    const pv_share share = pv_share_of(g, items, count, contiguous);
    if (share.first >= share.end) return;
    const uint base = pv_level_base(counters, level);
    const uint set = (g + set_base) % sets;
    pv_journal j = PV_SEGMENT_JOURNAL;
    PV_FOR_ENTRIES(i, share)
    if (!pv_aggregate_node(nodes, heap, set, pool[base + i].node, 0, &j)) return;
}
