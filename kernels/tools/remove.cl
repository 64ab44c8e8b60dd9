// @weight scales-tip
/* remove — empties the leaf voxels whose centres lie inside the swept tip (the weight scales the
 * tip). Material left within 1.5 voxels of the cut gets the cut's surface: normals facing out of
 * the remaining material, i.e. toward the removed region. */

#define REMOVE_SHELL 1.5f

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (node->meta == PV_META_EMPTY && !pv_has_children(node)) return PV_SKIP;
    if (!pv_cube_may_touch(s, cube, REMOVE_SHELL)) return PV_SKIP;
    /* A leaf voxel is applied either way (tool_leaf tests its centre): spare the corner tests. */
    if (cube->size == 1u) return PV_APPLY;
    if (pv_cube_inside(s, cube, 0.0f)) return PV_APPLY;
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    if (cube->size > 1u) {
        out.meta = PV_META_EMPTY;
        return out;
    }
    const float3 p = pv_cube_centre(cube);
    if (pv_swept_contains(s, p.x, p.y, p.z)) {
        out.meta = PV_META_EMPTY;
        return out;
    }
    if (out.meta != PV_META_SOLID) return out;
    float distance, normal[3];
    if (pv_swept_surface(s, p.x, p.y, p.z, &distance, normal) && distance <= REMOVE_SHELL) {
        const float inward[3] = {-normal[0], -normal[1], -normal[2]};
        pv_set_surface(&out, inward, distance);
    }
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
