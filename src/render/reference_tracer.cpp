#include "polyvox/render/reference_tracer.h"

#include <algorithm>
#include <cmath>

#include "polyvox/core/srgb.h"
#include "polyvox/gpu/surface.h"
#include "polyvox/render/trace_constants.h"

namespace pv::render {
namespace {

glm::vec3 entry_normal(glm::vec3 o, glm::vec3 d, glm::vec3 inv, glm::vec3 lo, float size) {
    const glm::vec3 tn = glm::min((lo - o) * inv, (lo + size - o) * inv);
    if (tn.x >= tn.y && tn.x >= tn.z) return {d.x > 0.0f ? -1.0f : 1.0f, 0.0f, 0.0f};
    if (tn.y >= tn.z) return {0.0f, d.y > 0.0f ? -1.0f : 1.0f, 0.0f};
    return {0.0f, 0.0f, d.z > 0.0f ? -1.0f : 1.0f};
}

struct Entry {
    uint32_t node;
    glm::vec3 lo;
    float size;
    float ta, tb;
};

}  // namespace

glm::vec3 shade(glm::vec3 albedo, glm::vec3 n, glm::vec3 dir, glm::vec3 light, glm::vec3 up) {
    if (glm::dot(n, dir) > 0.0f) n = -n;
    const float hemi = 0.5f + 0.5f * glm::dot(n, up);
    const float ambient = PV_LIGHT_GROUND + (PV_LIGHT_SKY - PV_LIGHT_GROUND) * hemi;
    const float key = PV_LIGHT_KEY * std::max(glm::dot(n, light), 0.0f);
    // Lit in linear light, shown sRGB-encoded (shaders/light.glsl).
    const float lit = ambient + key;
    return {linear_to_srgb(srgb_to_linear(albedo.r) * lit), linear_to_srgb(srgb_to_linear(albedo.g) * lit),
            linear_to_srgb(srgb_to_linear(albedo.b) * lit)};
}

TraceResult trace_svo(const std::vector<pv_node>& nodes, uint32_t root, uint32_t depth, glm::vec3 o,
                      glm::vec3 dir, float t_start, float pixel_angle, glm::vec3 light, glm::vec3 up) {
    TraceResult r;
    glm::vec3 d = dir;
    for (int i = 0; i < 3; ++i)
        if (std::fabs(d[i]) < PV_TRACE_MIN_DIRECTION)
            d[i] = d[i] < 0.0f ? -PV_TRACE_MIN_DIRECTION : PV_TRACE_MIN_DIRECTION;
    const glm::vec3 inv = 1.0f / d;
    const float extent = float(1u << depth);
    const glm::vec3 ta = (glm::vec3(0.0f) - o) * inv, tb = (glm::vec3(extent) - o) * inv;
    const glm::vec3 tn = glm::min(ta, tb), tf = glm::max(ta, tb);
    const float t0 = std::max(std::max(std::max(tn.x, tn.y), tn.z), t_start);
    const float t1 = std::min(std::min(tf.x, tf.y), tf.z);
    if (!(t0 < t1) || root == PV_NONE || root >= nodes.size()) return r;

    Entry stack[PV_TRACE_STACK_SIZE];
    int sp = 0;
    stack[sp++] = {root, glm::vec3(0.0f), extent, t0, t1};
    float transmittance = 1.0f;

    while (sp > 0 && transmittance >= PV_TRACE_MIN_TRANSMITTANCE) {
        const Entry e = stack[--sp];
        ++r.visits;
        const pv_node& n = nodes[e.node];
        const uint32_t meta = n.meta;
        if (meta != PV_META_SOLID && meta != PV_META_MIXED) continue;
        const bool lod = e.size <= PV_LOD_SCALE * pixel_angle * e.ta;

        if (meta == PV_META_MIXED && !lod) {
            const float half = e.size * 0.5f;
            const glm::vec3 tm = (e.lo + half - o) * inv;
            uint32_t first = (d.x > 0.0f ? (tm.x <= e.ta) : (tm.x > e.ta)) ? 1u : 0u;
            if (d.y > 0.0f ? (tm.y <= e.ta) : (tm.y > e.ta)) first |= 2u;
            if (d.z > 0.0f ? (tm.z <= e.ta) : (tm.z > e.ta)) first |= 4u;
            glm::vec3 ev = tm;
            for (int i = 0; i < 3; ++i)
                if (!(tm[i] > e.ta && tm[i] < e.tb)) ev[i] = 3.0e38f;
            int a[3] = {0, 1, 2};
            if (ev[a[1]] < ev[a[0]]) std::swap(a[0], a[1]);
            if (ev[a[2]] < ev[a[1]]) std::swap(a[1], a[2]);
            if (ev[a[1]] < ev[a[0]]) std::swap(a[0], a[1]);
            const int crossings = int(ev[a[0]] < 3.0e38f) + int(ev[a[1]] < 3.0e38f) + int(ev[a[2]] < 3.0e38f);
            uint32_t c[4];
            c[0] = first;
            for (int k = 0; k < 3; ++k) c[k + 1] = c[k] ^ (1u << a[k]);
            const float s[5] = {e.ta, ev[a[0]], ev[a[1]], ev[a[2]], 0.0f};
            for (int k = crossings; k >= 0; --k) {
                const float sa = s[k], sb = k == crossings ? e.tb : s[k + 1];
                const uint32_t child = n.child[c[k]];
                if (child == PV_NONE || !(sa < sb) || sp >= PV_TRACE_STACK_SIZE || child >= nodes.size())
                    continue;
                const glm::vec3 bits(float(c[k] & 1u), float((c[k] >> 1) & 1u), float((c[k] >> 2) & 1u));
                stack[sp++] = {child, e.lo + bits * half, half, sa, sb};
            }
            continue;
        }

        float normal[3], offset = 0.0f;
        const bool has_surface = pv_surface_decode(n.surface, normal, &offset) != 0;
        const glm::vec3 nrm =
            has_surface ? glm::vec3(normal[0], normal[1], normal[2]) : entry_normal(o, d, inv, e.lo, e.size);
        float alpha = 1.0f, t_hit = e.ta;
        if (meta == PV_META_MIXED) {
            const float coverage = float(n.attr[PV_ATTR_COVERAGE]) / float(PV_COVERAGE_FULL);
            alpha = coverage >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - coverage, (e.tb - e.ta) / e.size);
        } else if (has_surface) {
            const glm::vec3 centre = e.lo + e.size * 0.5f;
            const float f0 = glm::dot(o - centre, nrm) - offset * e.size;
            const float dn = glm::dot(d, nrm);
            const float f_na = f0 + dn * e.ta;
            if (f_na <= 0.0f) {
                alpha = 1.0f;
            } else if (dn < 0.0f) {
                t_hit = -f0 / dn;
                alpha = t_hit <= e.tb ? 1.0f : 0.0f;
            } else {
                alpha = 0.0f;
            }
        }
        if (alpha <= 0.0f) continue;
        const uint32_t rgba = n.attr[PV_ATTR_COLOUR];
        const glm::vec3 albedo(pv_rgba8_channel(rgba, 0), pv_rgba8_channel(rgba, 1),
                               pv_rgba8_channel(rgba, 2));
        r.colour += transmittance * alpha * shade(albedo, nrm, d, light, up);
        if (r.t_hit < 0.0f) r.t_hit = t_hit;
        transmittance *= 1.0f - alpha;
    }
    r.alpha = 1.0f - transmittance;
    return r;
}

ReferenceImage render_reference(const VoxelStateSnapshot& snapshot, const VoxelState& state,
                                const FrameDesc& frame, const View& view) {
    ReferenceImage img;
    img.width = view.width;
    img.height = view.height;
    const size_t pixels = size_t(view.width) * size_t(view.height);
    img.rgba.assign(pixels, frame.background);
    img.depth.assign(pixels, 1.0f);
    img.visits.assign(pixels, 0);

    std::vector<SvoDraw> draws;
    for (const SvoInstance& s : frame.svos) draws.push_back(make_svo_draw(s, state.depth(s.svo), view));
    const glm::mat4 world_from_clip = glm::inverse(view.projection * view.view);
    const glm::vec3 eye_world = glm::vec3(glm::inverse(view.view)[3]);

    for (size_t index : draw_order(draws)) {
        const SvoDraw& dr = draws[index];
        const glm::mat4 svo_from_world = glm::inverse(world_from_svo(frame.svos[index]));
        const uint32_t root = snapshot.heads.at(dr.slot);
        for (int y = 0; y < view.height; ++y)
            for (int x = 0; x < view.width; ++x) {
                // The pixel centre's ray, as the rasteriser interpolates it on the proxy.
                const glm::vec2 ndc((float(x) + 0.5f) / float(view.width) * 2.0f - 1.0f,
                                    (float(y) + 0.5f) / float(view.height) * 2.0f - 1.0f);
                glm::vec4 far = world_from_clip * glm::vec4(ndc, 1.0f, 1.0f);
                const glm::vec3 target = glm::vec3(far) / far.w;
                const glm::vec3 o = glm::vec3(svo_from_world * glm::vec4(eye_world, 1.0f));
                const glm::vec3 d = glm::normalize(glm::vec3(svo_from_world * glm::vec4(target, 1.0f)) - o);
                const float dn = glm::dot(glm::vec3(dr.near_svo), d);
                const float t_start =
                    dn > 0.0f ? -(glm::dot(glm::vec3(dr.near_svo), o) + dr.near_svo.w) / dn : 3.0e38f;
                // The proxy covers the pixel exactly when the ray meets the truncated box.
                const glm::vec3 inv = 1.0f / d;
                const glm::vec3 ta = -o * inv, tb = (glm::vec3(dr.extent) - o) * inv;
                const glm::vec3 tn = glm::min(ta, tb), tf = glm::max(ta, tb);
                const float t0 = std::max(std::max(std::max(tn.x, tn.y), tn.z), t_start);
                const float t1 = std::min(std::min(tf.x, tf.y), tf.z);
                if (!(t0 < t1)) continue;
                const size_t p = size_t(y) * size_t(view.width) + size_t(x);
                const TraceResult r = trace_svo(snapshot.nodes, root, dr.depth, o, d, t_start, dr.pixel_angle,
                                                dr.light_svo, dr.up_svo);
                ++img.rays;
                img.total_visits += r.visits;
                img.visits[p] += r.visits;
                if (r.alpha <= 0.0f) continue;
                ++img.hit_rays;
                img.hit_visits += r.visits;
                const glm::vec4 clip = dr.clip_from_svo * glm::vec4(o + d * r.t_hit, 1.0f);
                const float depth = std::clamp(clip.z / clip.w * 0.5f + 0.5f, 0.0f, 1.0f);
                if (!(depth < img.depth[p])) continue;  // GL_LESS
                img.depth[p] = depth;
                img.rgba[p] = glm::vec4(r.colour, r.alpha) + (1.0f - r.alpha) * img.rgba[p];
            }
    }
    return img;
}

}  // namespace pv::render
