// @weight strength
/* smooth — a majority filter over each voxel's 3x3x3 neighbourhood, read from the tree as it was
 * before the stroke: a voxel inside the swept tip becomes material when at least 14 of the 27
 * voxels are, taking their mean colour (blended with its own by the weight), and empty otherwise.
 * It reads neighbours, so it always works at the leaves and may create them. */

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    const float3 p = pv_cube_centre(cube);
    if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
    uint count = 0u, sum[4] = {0u, 0u, 0u, 0u};
    float normal[3] = {0.0f, 0.0f, 0.0f};
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const pv_node v =
                    pv_tree_voxel(tree, (int)cube->x + dx, (int)cube->y + dy, (int)cube->z + dz);
                if (v.meta != PV_META_SOLID) {
                    /* Material grows away from empty neighbours: accumulate the outward direction. */
                    normal[0] += (float)dx;
                    normal[1] += (float)dy;
                    normal[2] += (float)dz;
                    continue;
                }
                ++count;
                for (int k = 0; k < 4; ++k) sum[k] += (v.attr[PV_ATTR_COLOUR] >> (8 * k)) & 0xFFu;
            }
    if (count < 14u) {
        out.meta = PV_META_EMPTY;
        return out;
    }
    uint avg = 0u;
    for (int k = 0; k < 4; ++k) avg |= ((sum[k] + count / 2u) / count) << (8 * k);
    const uint own = out.meta == PV_META_SOLID ? out.attr[PV_ATTR_COLOUR] : avg;
    out.meta = PV_META_SOLID;
    out.attr[PV_ATTR_COLOUR] = pv_blend_rgba8(own, avg, s->weight);
    out.surface[0] = out.surface[1] = out.surface[2] = 0;
    const float len = sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (len > 0.0f) {
        const float n[3] = {normal[0] / len, normal[1] / len, normal[2] / len};
        pv_set_surface(&out, n, 0.0f);
    }
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
