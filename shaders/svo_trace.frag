#version 450 core
// svo_trace.frag — one cone trace per fragment of an SVO's proxy box (design document 4.2.5).
// Output: premultiplied colour and coverage (blended ONE, ONE_MINUS_SRC_ALPHA), and the depth
// of the first contributing sample so controllers, brush previews and the UI composite with it.
#include "polyvox/gpu/node_layout.h"
#include "polyvox/gpu/surface.h"
#include "polyvox/render/trace_constants.h"
#include "nodes.glsl"
#include "surface.glsl"
#include "light.glsl"
#include "trace.glsl"

in vec3 v_svo_position;
flat in uint v_slot;

uniform mat4 u_clip_from_svo;
uniform vec3 u_eye_svo;
uniform vec4 u_near_svo;     // the cap plane in SVO coordinates; >= 0 in front
uniform uint u_depth;
uniform float u_pixel_angle;
uniform vec3 u_light_svo;
uniform vec3 u_up_svo;
uniform int u_output;        // PV_OUTPUT_*
uniform bool u_count;        // add to the debug counters

layout(std430, binding = PV_BINDING_COUNTERS) restrict buffer Counters { uint counters[]; };

layout(location = 0) out vec4 o_colour;

void main() {
    vec3 d = normalize(v_svo_position - u_eye_svo);
    // Rays start on the cap plane when the eye is inside (or near) the box.
    float dn = dot(u_near_svo.xyz, d);
    float t_start = dn > 0.0 ? -(dot(u_near_svo.xyz, u_eye_svo) + u_near_svo.w) / dn : 3.0e38;
    Trace r = trace_svo(heads[v_slot], u_depth, u_eye_svo, d, t_start, u_pixel_angle, u_light_svo, u_up_svo);
    if (u_count) {
        atomicAdd(counters[PV_COUNTER_RAYS], 1u);
        atomicAdd(counters[PV_COUNTER_VISITS], r.visits);
        if (r.alpha > 0.0) {
            atomicAdd(counters[PV_COUNTER_HIT_RAYS], 1u);
            atomicAdd(counters[PV_COUNTER_HIT_VISITS], r.visits);
        }
    }
    if (u_output == PV_OUTPUT_VISITS) {
        o_colour = vec4(vec3(min(float(r.visits) / 64.0, 1.0)), 1.0);
        gl_FragDepth = gl_FragCoord.z;
        return;
    }
    if (r.alpha <= 0.0) discard;
    vec4 clip = u_clip_from_svo * vec4(u_eye_svo + d * r.t_hit, 1.0);
    gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
    o_colour = vec4(r.colour, r.alpha);
}
