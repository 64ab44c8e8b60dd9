#version 450 core
// overlay.vert — brush-tip previews and box outlines: world-space meshes and lines.

layout(location = 0) in vec3 a_position;  // model space
layout(location = 1) in vec3 a_normal;    // model space; zero for lines (unlit)

uniform mat4 u_clip_from_model;
uniform mat3 u_world_normal;  // inverse transpose of the model's linear part

out vec3 v_normal;

void main() {
    v_normal = u_world_normal * a_normal;
    gl_Position = u_clip_from_model * vec4(a_position, 1.0);
}
