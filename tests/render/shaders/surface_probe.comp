#version 450 core
// surface_probe.comp — decodes surface bytes and reports shared constants, so a test can check
// the GLSL twins against include/polyvox/gpu/surface.h and the C constants.
#include "polyvox/gpu/node_layout.h"
#include "polyvox/gpu/surface.h"
#include "polyvox/render/trace_constants.h"
#include "surface.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Out { vec4 decoded[]; };
layout(std430, binding = 1) writeonly buffer Constants { uint constants[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i == 0u) {
        constants[0] = uint(PV_NODE_SIZE);
        constants[1] = PV_NONE;
        constants[2] = PV_META_MIXED;
        constants[3] = PV_COVERAGE_FULL;
        constants[4] = uint(PV_TRACE_STACK_SIZE);
        constants[5] = floatBitsToUint(PV_TRACE_MIN_TRANSMITTANCE);
        constants[6] = uint(PV_NODE_OFFSET_CHILD);
    }
    if (i >= 65536u) return;
    uvec3 s = uvec3(i & 255u, i >> 8, (i * 7u) & 255u);
    decoded[i] = surface_present(s) ? vec4(surface_normal(s), surface_offset(s)) : vec4(0.0);
}
