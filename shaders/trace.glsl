// trace.glsl — the cone trace of one SVO along one eye ray (design document 4.2.5).
// Twin: trace_svo() in src/render/reference_tracer.cpp (one loop there; the same nodes in the same
// order here), docs/renderer.md explains the rules. Units: SVO voxels; the ray is o + t d with |d| = 1,
// so t is a distance in voxels.

struct Trace {
    vec3 colour;   // premultiplied by alpha
    float alpha;   // 1 - remaining transmittance
    float t_hit;   // the first contributing sample's distance; -1 when nothing contributed
    uint visits;   // nodes popped from the stack
};

// Entry-face normal of the cube [lo, lo + size) for a ray entering at its slab maximum.
vec3 entry_normal(vec3 o, vec3 d, vec3 inv, vec3 lo, float size) {
    vec3 tn = min((lo - o) * inv, (lo + size - o) * inv);
    if (tn.x >= tn.y && tn.x >= tn.z) return vec3(d.x > 0.0 ? -1.0 : 1.0, 0.0, 0.0);
    if (tn.y >= tn.z) return vec3(0.0, d.y > 0.0 ? -1.0 : 1.0, 0.0);
    return vec3(0.0, 0.0, d.z > 0.0 ? -1.0 : 1.0);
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

    uint st_node[PV_TRACE_STACK_SIZE];
    vec4 st_box[PV_TRACE_STACK_SIZE];  // lo.xyz, size
    vec2 st_t[PV_TRACE_STACK_SIZE];    // the ray's interval inside the node
    int sp = 0;
    st_node[0] = root;
    st_box[0] = vec4(0.0, 0.0, 0.0, extent);
    st_t[0] = vec2(t0, t1);
    sp = 1;
    float transmittance = 1.0;

    // Two nested loops, so the sampling code runs once per sample, not once per node: the inner
    // loop pops and descends until it reaches a node to sample whole (llvmpipe runs both sides of
    // a divergent branch, so one loop holding both would pay for the sampling at every step).
    // The nodes visited and their order are those of a single loop (and of the reference).
    while (sp > 0 && transmittance >= PV_TRACE_MIN_TRANSMITTANCE) {
        uint node = PV_NONE, w0 = 0u;
        uvec2 ref = uvec2(0u);
        vec3 lo = vec3(0.0);
        float size = 0.0, na = 0.0, nb = 0.0;
        bool found = false;
        // The nearest child of the node just descended stays in registers (`next`) instead of
        // being pushed and popped at once; only its farther siblings go on the stack.
        bool has_next = false;
        uint next_node = PV_NONE;
        vec4 next_box = vec4(0.0);
        vec2 next_t = vec2(0.0);
        while (has_next || sp > 0) {
            if (has_next) {
                node = next_node;
                lo = next_box.xyz;
                size = next_box.w;
                na = next_t.x;
                nb = next_t.y;
                has_next = false;
            } else {
                --sp;
                node = st_node[sp];
                lo = st_box[sp].xyz;
                size = st_box[sp].w;
                na = st_t[sp].x;
                nb = st_t[sp].y;
            }
            r.visits += 1u;
            ref = node_ref(node);
            w0 = node_read(ref, 0u);
            uint m = w0 & 255u;
            if (m != PV_META_SOLID && m != PV_META_MIXED) continue;
            // Level of detail: a node no larger than the cone's footprint is sampled whole.
            if (m == PV_META_SOLID || size <= PV_LOD_SCALE * pixel_angle * na) {
                found = true;
                break;
            }
            // Children in the order the ray meets them: start octant, then one bit flips at each
            // mid-plane crossed inside (na, nb).
            float half_size = size * 0.5;
            vec3 tm = (lo + half_size - o) * inv;
            uint first = (d.x > 0.0 ? (tm.x <= na) : (tm.x > na)) ? 1u : 0u;
            if (d.y > 0.0 ? (tm.y <= na) : (tm.y > na)) first |= 2u;
            if (d.z > 0.0 ? (tm.z <= na) : (tm.z > na)) first |= 4u;
            vec3 ev = tm;
            for (int i = 0; i < 3; ++i)
                if (!(tm[i] > na && tm[i] < nb)) ev[i] = 3.0e38;
            int a0 = 0, a1 = 1, a2 = 2, tmp;
            if (ev[a1] < ev[a0]) { tmp = a0; a0 = a1; a1 = tmp; }
            if (ev[a2] < ev[a1]) { tmp = a1; a1 = a2; a2 = tmp; }
            if (ev[a1] < ev[a0]) { tmp = a0; a0 = a1; a1 = tmp; }
            int crossings = int(ev[a0] < 3.0e38) + int(ev[a1] < 3.0e38) + int(ev[a2] < 3.0e38);
            uint c0 = first, c1 = c0 ^ (1u << a0), c2 = c1 ^ (1u << a1), c3 = c2 ^ (1u << a2);
            float s1 = ev[a0], s2 = ev[a1], s3 = ev[a2];
            // Push back to front so the nearest child is popped first (it is kept in `next`).
            for (int k = crossings; k >= 0; --k) {
                uint c = k == 0 ? c0 : (k == 1 ? c1 : (k == 2 ? c2 : c3));
                float sa = k == 0 ? na : (k == 1 ? s1 : (k == 2 ? s2 : s3));
                float sb = k == crossings ? nb : (k == 0 ? s1 : (k == 1 ? s2 : s3));
                uint child = node_read(ref, PV_CHILD_WORD + c);
                if (child == PV_NONE || !(sa < sb)) continue;
                vec4 box = vec4(lo + vec3(uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u)) * half_size, half_size);
                if (k == 0) {
                    has_next = true;
                    next_node = child;
                    next_box = box;
                    next_t = vec2(sa, sb);
                } else if (sp < PV_TRACE_STACK_SIZE) {
                    st_node[sp] = child;
                    st_box[sp] = box;
                    st_t[sp] = vec2(sa, sb);
                    ++sp;
                }
            }
        }
        if (!found) break;
        uint meta = w0 & 255u;

        // Sample the node whole.
        uvec3 s = surface_bytes(w0);
        bool has_surface = surface_present(s);
        vec3 n = has_surface ? surface_normal(s) : entry_normal(o, d, inv, lo, size);
        float alpha, t_hit = na;
        if (meta == PV_META_MIXED) {
            // A coarse sample: coverage is the node's material fraction; over the chord the ray
            // runs inside it, Beer-Lambert with that density (a full crossing gives the coverage).
            float coverage = float(node_read(ref, PV_COVERAGE_WORD)) / float(PV_COVERAGE_FULL);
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
        if (alpha <= 0.0) continue;
        vec3 albedo = unpack_colour(node_read(ref, PV_COLOUR_WORD)).rgb;
        r.colour += transmittance * alpha * shade(albedo, n, d, light, up);
        if (r.t_hit < 0.0) r.t_hit = t_hit;
        transmittance *= 1.0 - alpha;
    }
    r.alpha = 1.0 - transmittance;
    return r;
}
