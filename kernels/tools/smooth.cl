// @weight strength
// @param falloff 0 1 0.5 how much less the tip's rim smooths than its centre (0: alike, 1: not at all)
// none at the rim)
/* smooth — a Gaussian blur of occupancy, thresholded at one half, so that bumps shrink, dents fill
 * and edges round off a little with every pass while flat surfaces stay where they are. For a leaf
 * voxel whose centre is inside the swept tip, read from the tree as it was before the segment:
 *
 *   S = the sum of w(dx) w(dy) w(dz) over the filled voxels of its 5x5x5 neighbourhood, w = the
 *       binomial weights 1 4 6 4 1 (a discrete Gaussian of variance 1), out of 16^3 = 4096;
 *   a = the strength there, pv_falloff_strength(s, centre, params[0]): the weight, falling off
 *       toward the tip's surface as `falloff` says;
 *   the new occupancy o + (S / 4096 - o) a is filled when at least 1/2: a filled voxel stays
 *       filled when (4096 - S) a <= 2048, an empty one fills when S a >= 2048 (one rounding of an
 *       exact integer times a, so the CPU reference decides every voxel the same way);
 *   a voxel left filled takes pv_blend_rgba8(own colour, mean, a) (a voxel that fills: the mean),
 *       mean = the weighted mean colour of the filled neighbours, per channel
 *       (sum of w c + S / 2) / S; its surface faces away from its empty neighbours.
 *
 * An empty voxel that stays empty is untouched. A straight edge of a block loses its voxel (its
 * S is (11/16)^2 4096 = 1936), a flat face keeps its own (11/16) and does not grow (5/16). It
 * reads neighbours, so it always works at the leaves and may create them. */

/* S as a threshold: half of the 4096 the weights sum to. */
#define SMOOTH_HALF 2048.0f
#define SMOOTH_TOTAL 4096u

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    const float3 p = pv_cube_centre(cube);
    if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
    const float a = pv_falloff_strength(s, p, s->params[0]);
    const uint binomial[5] = {1u, 4u, 6u, 4u, 1u};
    uint filled = 0u, sum[4] = {0u, 0u, 0u, 0u};
    float normal[3] = {0.0f, 0.0f, 0.0f};
    for (int dz = -2; dz <= 2; ++dz)
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const uint w = binomial[dx + 2] * binomial[dy + 2] * binomial[dz + 2];
                const pv_node v =
                    pv_tree_voxel(tree, (int)cube->x + dx, (int)cube->y + dy, (int)cube->z + dz);
                if (v.meta != PV_META_SOLID) {
                    /* Material faces away from empty neighbours: accumulate the outward direction. */
                    normal[0] += (float)w * (float)dx;
                    normal[1] += (float)w * (float)dy;
                    normal[2] += (float)w * (float)dz;
                    continue;
                }
                filled += w;
                for (int k = 0; k < 4; ++k) sum[k] += w * ((v.attr[PV_ATTR_COLOUR] >> (8 * k)) & 0xFFu);
            }
    const int was = out.meta == PV_META_SOLID;
    const int is = was ? (float)(SMOOTH_TOTAL - filled) * a <= SMOOTH_HALF : (float)filled * a >= SMOOTH_HALF;
    if (!is) {
        if (was) out.meta = PV_META_EMPTY;
        return out;
    }
    uint mean = 0u;
    for (int k = 0; k < 4; ++k) mean |= ((sum[k] + filled / 2u) / filled) << (8 * k);
    out.attr[PV_ATTR_COLOUR] = pv_blend_rgba8(was ? out.attr[PV_ATTR_COLOUR] : mean, mean, a);
    if (!was) out.attr[PV_ATTR_TOOL] = 0u;
    out.meta = PV_META_SOLID;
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
