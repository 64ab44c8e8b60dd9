// trace.glsl — the cone trace of one SVO along one eye ray (design document 4.2.5).
// Twin: trace_svo() in src/render/reference_tracer.cpp (a stack of pending nodes there; the same
// nodes in the same order here), docs/renderer.md explains the rules. Units: SVO voxels; the ray
// is o + t d with |d| = 1, so t is a distance in voxels.

struct Trace {
    vec3 colour;   // premultiplied by alpha
    float alpha;   // 1 - remaining transmittance
    float t_hit;   // the first contributing sample's distance; -1 when nothing contributed
    uint visits;   // nodes visited (the reference's pops)
};

// Entry-face normal of the cube [lo, lo + size) for a ray entering at its slab maximum.
vec3 entry_normal(vec3 o, vec3 d, vec3 inv, vec3 lo, float size) {
    vec3 tn = min((lo - o) * inv, (lo + size - o) * inv);
    if (tn.x >= tn.y && tn.x >= tn.z) return vec3(d.x > 0.0 ? -1.0 : 1.0, 0.0, 0.0);
    if (tn.y >= tn.z) return vec3(0.0, d.y > 0.0 ? -1.0 : 1.0, 0.0);
    return vec3(0.0, 0.0, d.z > 0.0 ? -1.0 : 1.0);
}

// The octant of the cube [lo, lo + size) the ray is in just after t (its entry into the cube):
// the far side of each mid-plane it crossed by then. The reference's "start octant".
uint first_octant(vec3 o, vec3 d, vec3 inv, vec3 lo, float size, float t) {
    vec3 tm = (lo + size * 0.5 - o) * inv;
    uint first = (d.x > 0.0 ? (tm.x <= t) : (tm.x > t)) ? 1u : 0u;
    if (d.y > 0.0 ? (tm.y <= t) : (tm.y > t)) first |= 2u;
    if (d.z > 0.0 ? (tm.z <= t) : (tm.z > t)) first |= 4u;
    return first;
}

Trace trace_svo(uint root, uint depth, vec3 o, vec3 dir, float t_start, float pixel_angle, vec3 light,
                vec3 up) {
    Trace r = Trace(vec3(0.0), 0.0, -1.0, 0u);
    // Nudge near-zero components so 1/d stays finite (the reference does the same).
    vec3 d = dir;
    for (int i = 0; i < 3; ++i)
        if (abs(d[i]) < PV_TRACE_MIN_DIRECTION) d[i] = d[i] < 0.0 ? -PV_TRACE_MIN_DIRECTION : PV_TRACE_MIN_DIRECTION;
    vec3 inv = 1.0 / d;
    float extent = float(1u << depth);
    vec3 ta = (vec3(0.0) - o) * inv, tb = (vec3(extent) - o) * inv;
    vec3 tn = min(ta, tb), tf = max(ta, tb);
    float t0 = max(max(max(tn.x, tn.y), tn.z), t_start);
    float t1 = min(min(tf.x, tf.y), tf.z);
    if (!(t0 < t1) || root == PV_NONE) return r;
    // A cube [lo, lo + size) is left through lo + far_side * size along each axis.
    vec3 far_side = vec3(greaterThan(d, vec3(0.0)));

    // The walk keeps one parent in registers and steps through its children in the order the ray
    // crosses them: the child it is in (octant oc) is entered at cna and left through the nearest
    // of its far planes, and the next child is across that plane. The stack holds only ancestors
    // that still have children ahead on the ray (one per level at most): a parent whose last
    // child is being entered is not kept. Going back up, the ancestor's cube follows from the
    // current one (cubes are aligned to their size) and its next child from where the ray leaves
    // the child it came back from, so no intervals are stored. Intervals are computed with the
    // reference's expressions, so both visit the same nodes, in the same order.
    uint st_node[PV_MAX_DEPTH];
    int st_level[PV_MAX_DEPTH];
    int sp = 0;
    uint parent = root;
    int plevel = 0;
    vec3 plo = vec3(0.0);
    float psize = extent, pnb = t1, cna = t0;
    uint oc = 0u;
    bool done = false, need_pop = false;
    float transmittance = 1.0;

    // The node to sample: the root first, if it is solid or small enough.
    uvec4 t0n = node_texel(root, 0u);
    vec3 lo = vec3(0.0);
    float size = extent, na = t0, nb = t1;
    r.visits = 1u;
    uint root_meta = t0n.x & 255u;
    bool to_sample =
        root_meta == PV_META_SOLID || (root_meta == PV_META_MIXED && size <= PV_LOD_SCALE * pixel_angle * na);
    done = !(root_meta == PV_META_MIXED && !to_sample);
    if (!done) oc = first_octant(o, d, inv, plo, psize, cna);

    // Two nested loops, so the sampling code runs once per sample, not once per node: the inner
    // loop steps, descends and goes back up until it reaches a node to sample whole (llvmpipe
    // runs both sides of a divergent branch, so one loop holding both would pay for the sampling
    // at every step).
    while (true) {
        while (!to_sample && !done) {
            // Back up to the nearest ancestor with children left. A loop rather than an `if`:
            // llvmpipe skips a loop no lane enters, but runs every `if` body.
            while (need_pop) {
                if (sp == 0) {
                    done = true;
                    break;
                }
                --sp;
                parent = st_node[sp];
                plevel = st_level[sp];
                uint up_log = depth - uint(plevel);
                float up_size = float(1u << up_log);
                // A power of two: multiplying by its reciprocal (built from the exponent) is exact.
                vec3 up_lo = floor(plo * uintBitsToFloat((127u - up_log) << 23)) * up_size;
                float half_up = up_size * 0.5;
                vec3 from = step(up_lo + half_up, plo);  // the child we come back from
                vec3 cfar = (up_lo + (from + far_side) * half_up - o) * inv;
                vec3 pfar = (up_lo + far_side * up_size - o) * inv;
                pnb = min(min(min(pfar.x, pfar.y), pfar.z), t1);
                float leave = min(min(cfar.x, cfar.y), cfar.z);
                uint axis = cfar.x == leave ? 1u : (cfar.y == leave ? 2u : 4u);
                oc = (uint(from.x) | (uint(from.y) << 1) | (uint(from.z) << 2)) ^ axis;
                cna = leave;
                plo = up_lo;
                psize = up_size;
                need_pop = !(cna < pnb);
            }
            if (done) break;
            // The child the ray is in, and where it leaves it.
            float half_size = psize * 0.5;
            vec3 clo = plo + vec3(uvec3(oc & 1u, (oc >> 1) & 1u, (oc >> 2) & 1u)) * half_size;
            vec3 cfar = (clo + far_side * half_size - o) * inv;
            float leave = min(min(cfar.x, cfar.y), cfar.z);
            float cnb = min(leave, pnb);
            uint axis = cfar.x == leave ? 1u : (cfar.y == leave ? 2u : 4u);
            uint child = node_child(parent, oc);
            bool last = !(cnb < pnb);
            bool descend = false;
            if (child != PV_NONE && cna < cnb) {
                r.visits += 1u;
                t0n = node_texel(child, 0u);
                lo = clo;
                size = half_size;
                na = cna;
                nb = cnb;
                uint m = t0n.x & 255u;
                bool filled = m == PV_META_SOLID || m == PV_META_MIXED;
                // Level of detail: a node no larger than the cone's footprint is sampled whole.
                to_sample = filled && (m == PV_META_SOLID || size <= PV_LOD_SCALE * pixel_angle * na);
                descend = filled && !to_sample;
            }
            if (descend) {
                if (!last && sp < PV_MAX_DEPTH) {
                    st_node[sp] = parent;
                    st_level[sp] = plevel;
                    ++sp;
                }
                parent = child;
                plevel += 1;
                plo = lo;
                psize = size;
                pnb = nb;
                oc = first_octant(o, d, inv, plo, psize, cna);
            } else {
                oc ^= axis;
                cna = cnb;
                need_pop = last;
            }
        }
        if (!to_sample) break;
        to_sample = false;

        // Sample the node whole.
        uint meta = t0n.x & 255u;
        uvec3 s = surface_bytes(t0n.x);
        bool has_surface = surface_present(s);
        vec3 n = has_surface ? surface_normal(s) : entry_normal(o, d, inv, lo, size);
        float alpha, t_hit = na;
        if (meta == PV_META_MIXED) {
            // A coarse sample: coverage is the node's material fraction; over the chord the ray
            // runs inside it, Beer-Lambert with that density (a full crossing gives the coverage).
            float coverage = float(t0n[PV_COVERAGE_WORD]) / float(PV_COVERAGE_FULL);
            alpha = coverage >= 1.0 ? 1.0 : 1.0 - pow(1.0 - coverage, (nb - na) / size);
        } else if (has_surface) {
            // Material lies where dot(p - centre, n) <= offset * size: the smooth surface.
            vec3 centre = lo + size * 0.5;
            float f0 = dot(o - centre, n) - surface_offset(s) * size;
            float dn = dot(d, n);
            float f_na = f0 + dn * na;
            if (f_na <= 0.0) {
                alpha = 1.0;
            } else if (dn < 0.0) {
                t_hit = -f0 / dn;
                alpha = t_hit <= nb ? 1.0 : 0.0;
            } else {
                alpha = 0.0;
            }
        } else {
            alpha = 1.0;
        }
        if (alpha > 0.0) {
            vec3 albedo = unpack_colour(t0n[PV_COLOUR_WORD]).rgb;
            r.colour += transmittance * alpha * shade(albedo, n, d, light, up);
            if (r.t_hit < 0.0) r.t_hit = t_hit;
            transmittance *= 1.0 - alpha;
        }
        if (transmittance < PV_TRACE_MIN_TRANSMITTANCE) break;
    }
    r.alpha = 1.0 - transmittance;
    return r;
}
