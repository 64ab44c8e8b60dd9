#version 450 core
// grid.vert — a square of the floor (y = 0) centred under the eye; grid.frag draws the lines.

uniform mat4 u_clip_from_world;
uniform vec3 u_centre;     // the eye, projected to the floor
uniform float u_radius;    // half the square's side, metres

out vec3 v_world;

void main() {
    // Two triangles from gl_VertexID: no vertex buffer needed.
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    vec2 c = corners[gl_VertexID] * u_radius;
    v_world = vec3(u_centre.x + c.x, 0.0, u_centre.z + c.y);
    gl_Position = u_clip_from_world * vec4(v_world, 1.0);
}
