// @weight scales-tip
/* flatten — levels the material under the tip to a plane. The plane passes through the segment's
 * end p1 with normal n = the tip's own z axis (its orientation applied to (0, 0, 1)); a voxel
 * centre c is above it when d = (c - p1) · n > 0, evaluated as ((cx - p1x) nx + (cy - p1y) ny)
 * + (cz - p1z) nz in float without contraction. Every leaf voxel whose centre is inside the swept
 * tip (the weight scales the tip) becomes empty when d > 0 and filled when d <= 0: filled voxels
 * keep their colour, empty ones take the stroke's colour. Material within 1.5 voxels under the
 * plane gets the plane as its surface. Voxels outside the tip are untouched. */

#define FLATTEN_SHELL 1.5f
/* A cube is taken as wholly on one side only when every corner is at least this far from the
 * plane, so that the rounding of d at its voxel centres cannot put one of them on the other side. */
#define FLATTEN_CLEAR 1.0f

PV_INLINE float flatten_height(const pv_stroke* s, float x, float y, float z) {
    return ((x - s->p1[0]) * s->axes[2][0] + (y - s->p1[1]) * s->axes[2][1]) + (z - s->p1[2]) * s->axes[2][2];
}

/* 1: every corner of the cube is at least `margin` above the plane, -1: at least `margin` below,
 * 0: neither. */
PV_INLINE int flatten_side(const pv_stroke* s, const pv_cube* cube, float margin) {
    int above = 0, below = 0;
    for (int c = 0; c < 8; ++c) {
        const float d = flatten_height(s, (float)(cube->x + ((c & 1) ? cube->size : 0u)),
                                       (float)(cube->y + ((c & 2) ? cube->size : 0u)),
                                       (float)(cube->z + ((c & 4) ? cube->size : 0u)));
        if (d >= margin) ++above;
        if (d <= -margin) ++below;
    }
    return above == 8 ? 1 : below == 8 ? -1 : 0;
}

int tool_descend(const pv_node* node, const pv_cube* cube, const pv_stroke* s) {
    if (!pv_cube_may_touch(s, cube, 0.0f)) return PV_SKIP;
    /* A leaf voxel is applied either way (tool_leaf tests its centre): spare the corner tests. */
    if (cube->size == 1u) return PV_APPLY;
    const int uniform = !pv_has_children(node);
    const int solid = uniform && node->meta == PV_META_SOLID, empty = uniform && !solid;
    /* Above the plane the tool only empties; deep below it only fills (colours and surfaces kept). */
    if (empty && flatten_side(s, cube, FLATTEN_CLEAR) == 1) return PV_SKIP;
    if (solid && flatten_side(s, cube, FLATTEN_SHELL + FLATTEN_CLEAR) == -1) return PV_SKIP;
    if (pv_cube_inside(s, cube, 0.0f)) {
        if (flatten_side(s, cube, FLATTEN_CLEAR) == 1) return PV_APPLY;
        if (empty && flatten_side(s, cube, FLATTEN_SHELL + FLATTEN_CLEAR) == -1) return PV_APPLY;
    }
    return PV_DESCEND;
}

pv_node tool_leaf(const pv_node* node, const pv_cube* cube, const pv_stroke* s, const pv_tree* tree) {
    pv_node out = *node;
    const uint colour = pv_pack_rgba8(s->colour);
    if (cube->size > 1u) {
        /* Applied only wholly inside the tip: clearly above the plane, or empty and deep below it. */
        if (flatten_side(s, cube, FLATTEN_CLEAR) == 1) {
            out.meta = PV_META_EMPTY;
            return out;
        }
        out.meta = PV_META_SOLID;
        out.surface[0] = out.surface[1] = out.surface[2] = 0;
        out.attr[PV_ATTR_COLOUR] = colour;
        out.attr[PV_ATTR_TOOL] = 0u;
        return out;
    }
    const float3 p = pv_cube_centre(cube);
    if (!pv_swept_contains(s, p.x, p.y, p.z)) return out;
    const float d = flatten_height(s, p.x, p.y, p.z);
    if (d > 0.0f) {
        out.meta = PV_META_EMPTY;
        return out;
    }
    if (out.meta != PV_META_SOLID) {
        out.meta = PV_META_SOLID;
        out.surface[0] = out.surface[1] = out.surface[2] = 0;
        out.attr[PV_ATTR_COLOUR] = colour;
        out.attr[PV_ATTR_TOOL] = 0u;
    }
    if (d > -FLATTEN_SHELL) {
        const float n[3] = {s->axes[2][0], s->axes[2][1], s->axes[2][2]};
        const float an = fmax(fabs(n[0]), fmax(fabs(n[1]), fabs(n[2])));
        out.surface[0] = out.surface[1] = out.surface[2] = 0;
        /* Like pv_brush_surface: a voxel whose own face is the plane stays bare, so flat regions collapse. */
        if (!(an > 0.9999f && fabs(-d - 0.5f) < 1e-3f)) pv_set_surface(&out, n, -d);
    }
    return out;
}

void tool_aggregate(const pv_node children[8], uint present, pv_node* parent) {
    pv_default_aggregate(children, present, parent);
}
