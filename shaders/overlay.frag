#version 450 core
// overlay.frag — flat colour, lit with the painting's key light when a normal is present, so a
// brush preview reads as a solid shape; premultiplied for ONE, ONE_MINUS_SRC_ALPHA blending.
#include "polyvox/render/trace_constants.h"

in vec3 v_normal;
uniform vec4 u_colour;  // straight alpha

layout(location = 0) out vec4 o_colour;

void main() {
    vec3 rgb = u_colour.rgb;
    if (dot(v_normal, v_normal) > 0.0) {
        vec3 n = normalize(v_normal);
        if (!gl_FrontFacing) n = -n;
        vec3 light = normalize(vec3(PV_LIGHT_DIR_X, PV_LIGHT_DIR_Y, PV_LIGHT_DIR_Z));
        rgb *= 0.55 + 0.45 * max(dot(n, light), 0.0);
    }
    o_colour = vec4(rgb * u_colour.a, u_colour.a);
}
