// @weight scales-tip
/* inflate — pushes the surface one voxel outward under the tip. A leaf voxel whose centre is
 * inside the swept tip, that is empty and has at least one filled face neighbour (6-neighbourhood,
 * read from the tree as it was before the segment), becomes filled with the rounded mean colour of
 * those neighbours. The weight scales the tip, so the reach from the tip's centre line is
 * weight × radius: a light press inflates only the middle of the stroke. Filled voxels never
 * change, so it never removes material and grows at most one voxel layer per segment. */

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    /* Uniform material has no empty voxel to fill. */
    if (node->meta == PV_META_SOLID && !pv_has_children(node)) return PV_SKIP;
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    /* It reads neighbours, so it works at the leaves (at the maximum depth DESCEND is APPLY). */
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    if (out.meta == PV_META_SOLID) return out;
    const float3 p = pv_cube_centre(cube);
    if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
    uint avg = 0u;
    if (!pv_grow_from_faces(tree, cube, &out, &avg)) return out;
    out.meta = PV_META_SOLID;
    out.attr[PV_ATTR_COLOUR] = avg;
    out.attr[PV_ATTR_TOOL] = 0u;
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
