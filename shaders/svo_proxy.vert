#version 450 core
// svo_proxy.vert — the truncated box of one SVO (src/render/svo_draw.cpp builds it): each vertex
// carries its SVO-space position and the SVO's Head Buffer slot to the trace.

layout(location = 0) in vec3 a_svo_position;
layout(location = 1) in uint a_slot;

uniform mat4 u_clip_from_svo;

out vec3 v_svo_position;
flat out uint v_slot;

void main() {
    v_svo_position = a_svo_position;
    v_slot = a_slot;
    gl_Position = u_clip_from_svo * vec4(a_svo_position, 1.0);
}
