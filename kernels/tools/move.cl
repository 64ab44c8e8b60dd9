// @weight strength
// @param falloff 0 1 0.5 how much less the tip's rim drags than its centre (0: alike, 1: not at all)
/* move — drags material along the segment, like a finger through clay. Every leaf voxel whose
 * centre c is inside the tip at the segment's end (the tip centred at p1, not the swept tip)
 * takes the whole state (filled or empty, colour, surface) of the leaf voxel holding the point
 *
 *   q = c - (p1 - p0) a,   a = pv_falloff_strength(end tip, c, params[0]),
 *
 * read from the tree as it was before the segment: a is the weight on the tip's centre, falling
 * off toward its surface as `falloff` says (measured from p1). Each coordinate is (c - d a) in
 * float, d = p1 - p0, and the voxel is floor(q); outside the grid is empty. So at weight 1 and
 * falloff 0 the material under the tip moves by exactly p1 - p0; a segment with p0 == p1 changes
 * nothing, and voxels outside the end tip never change. */

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    /* A dab drags nothing. */
    if (s->p1[0] == s->p0[0] && s->p1[1] == s->p0[1] && s->p1[2] == s->p0[2]) return PV_SKIP;
    const pv_stroke end = pv_tip_at_end(s);
    /* The margin covers the end tip's bounds being the whole segment's. */
    if (!pv_cube_may_touch(&end, cube, 1.0f)) return PV_SKIP;
    /* Each voxel reads its own source: work at the leaves (at the maximum depth DESCEND is APPLY). */
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    const pv_stroke end = pv_tip_at_end(s);
    const float3 p = pv_cube_centre(cube);
    if (!pv_swept_contains(&end, p.x, p.y, p.z)) return out;
    const float a = pv_falloff_strength(&end, p, s->params[0]);
    const float qx = p.x - (s->p1[0] - s->p0[0]) * a;
    const float qy = p.y - (s->p1[1] - s->p0[1]) * a;
    const float qz = p.z - (s->p1[2] - s->p0[2]) * a;
    /* Sources beyond the grid's reach (a segment far longer than the grid) read as empty. */
    const float side = (float)(1u << s->depth);
    if (!(qx >= 0.0f && qy >= 0.0f && qz >= 0.0f && qx < side && qy < side && qz < side)) {
        out.meta = PV_META_EMPTY;
        return out;
    }
    const pv_node from = pv_tree_voxel(tree, (int)floor(qx), (int)floor(qy), (int)floor(qz));
    out.meta = from.meta;
    for (int k = 0; k < 3; ++k) {
        out.surface[k] = from.surface[k];
        out.attr[k] = from.attr[k];
    }
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
