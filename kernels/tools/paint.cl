// @weight strength
/* paint — recolours material that already exists inside the swept tip, blending toward the
 * stroke's colour by the weight. Never creates geometry: empty nodes are skipped, so no child is
 * ever created (collapsed nodes are split only to recolour part of them). */

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (node->meta == PV_META_EMPTY && !pv_has_children(node)) return PV_SKIP;
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    /* A leaf voxel is applied either way (tool_leaf tests its centre): spare the corner tests. */
    if (cube->size == 1u) return PV_APPLY;
    /* A uniform node wholly inside takes the colour at once. */
    if (node->meta == PV_META_SOLID && !pv_has_children(node) && pv_cube_inside(s, cube, 0.0f))
        return PV_APPLY;
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    if (out.meta != PV_META_SOLID) return out;
    if (cube->size == 1u) {
        const float3 p = pv_cube_centre(cube);
        if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
    }
    out.attr[PV_ATTR_COLOUR] = pv_blend_rgba8(out.attr[PV_ATTR_COLOUR], pv_pack_rgba8(s->colour), s->weight);
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
