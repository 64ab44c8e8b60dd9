/* Reports the node, heap-set, journal, heap-summary and stroke layouts as OpenCL C sees them, for
 * comparison with the C++ side. */
#include "polyvox/gpu/heap_summary.h"
#include "polyvox/gpu/journal.h"
#include "polyvox/gpu/node_layout.h"
#include "polyvox/gpu/stroke.h"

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
    out[28] = (uint)sizeof(pv_quat);
    out[29] = PV_OFFSET(pv_quat, x);
    out[30] = PV_OFFSET(pv_quat, y);
    out[31] = PV_OFFSET(pv_quat, z);
    out[32] = PV_OFFSET(pv_quat, w);
    out[33] = (uint)sizeof(pv_stroke);
    out[34] = PV_OFFSET(pv_stroke, p0);
    out[35] = PV_OFFSET(pv_stroke, p1);
    out[36] = PV_OFFSET(pv_stroke, extent);
    out[37] = PV_OFFSET(pv_stroke, orientation.x);
    out[38] = PV_OFFSET(pv_stroke, orientation.y);
    out[39] = PV_OFFSET(pv_stroke, orientation.z);
    out[40] = PV_OFFSET(pv_stroke, orientation.w);
    out[41] = PV_OFFSET(pv_stroke, colour);
    out[42] = PV_OFFSET(pv_stroke, params);
    out[43] = PV_OFFSET(pv_stroke, weight);
    out[44] = PV_OFFSET(pv_stroke, speed);
    out[45] = PV_OFFSET(pv_stroke, phase);
    out[46] = PV_OFFSET(pv_stroke, shape);
    out[47] = PV_OFFSET(pv_stroke, root);
    out[48] = PV_OFFSET(pv_stroke, depth);
    out[49] = PV_OFFSET(pv_stroke, axes);
    out[50] = PV_OFFSET(pv_stroke, ab_unit);
    out[51] = PV_OFFSET(pv_stroke, ab_axes);
    out[52] = PV_OFFSET(pv_stroke, bounds_min);
    out[53] = PV_OFFSET(pv_stroke, bounds_max);
    out[54] = PV_OFFSET(pv_stroke, scale);
}
