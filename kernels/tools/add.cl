// @weight scales-tip
/* add — solid material of the stroke's colour in the swept tip. At weight 1, exactly the leaf
 * voxels whose centres lie inside the swept tip; the weight scales the tip's extents. */

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    /* A leaf voxel is applied either way (tool_leaf tests its centre): spare the corner tests. */
    if (cube->size == 1u) return PV_APPLY;
    /* A cube at least one voxel deep inside is uniform interior: fill it whole, no surface. */
    if (pv_cube_inside(s, cube, 1.0f)) return PV_APPLY;
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    if (cube->size > 1u) {
        out.meta = PV_META_SOLID;
        out.surface[0] = out.surface[1] = out.surface[2] = 0;
    } else {
        const float3 p = pv_cube_centre(cube);
        if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
        out.meta = PV_META_SOLID;
        pv_brush_surface(s, p, &out);
    }
    out.attr[PV_ATTR_COLOUR] = pv_pack_rgba8(s->colour);
    out.attr[PV_ATTR_TOOL] = 0u;
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
