/* Reports the node and heap-set layout as OpenCL C sees it, for comparison with the C++ side. */
#include "polyvox/gpu/heap_summary.h"
#include "polyvox/gpu/journal.h"
#include "polyvox/gpu/node_layout.h"

#define PV_OFFSET(type, field) ((uint)((size_t) & (((type*)0)->field)))

kernel void layout_probe(global uint* out) {
    if (get_global_id(0) != 0) return;
    out[0] = (uint)sizeof(pv_node);
    out[1] = PV_OFFSET(pv_node, meta);
    out[2] = PV_OFFSET(pv_node, surface);
    out[3] = PV_OFFSET(pv_node, attr[0]);
    out[4] = PV_OFFSET(pv_node, attr[1]);
    out[5] = PV_OFFSET(pv_node, attr[2]);
    for (int c = 0; c < 8; ++c) out[6 + c] = PV_OFFSET(pv_node, child[c]);
    out[14] = (uint)sizeof(pv_heap_set);
    out[15] = PV_OFFSET(pv_heap_set, head);
    out[16] = PV_OFFSET(pv_heap_set, middle);
    out[17] = PV_OFFSET(pv_heap_set, length);
    out[18] = PV_OFFSET(pv_heap_set, after_middle);
    out[19] = PV_NONE;
    out[20] = PV_FORMAT_VERSION;
    out[21] = (uint)sizeof(pv_journal_entry);
    out[22] = PV_OFFSET(pv_journal_entry, node);
    out[23] = PV_OFFSET(pv_journal_entry, before);
    out[24] = (uint)sizeof(pv_heap_summary);
    out[25] = PV_OFFSET(pv_heap_summary, min_length);
    out[26] = PV_OFFSET(pv_heap_summary, max_length);
    out[27] = PV_OFFSET(pv_heap_summary, total);
}
