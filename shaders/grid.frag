#version 450 core
// grid.frag — anti-aliased lines every u_spacing metres (every tenth brighter), fading with
// distance so the floor ends softly instead of at the square's edge.

in vec3 v_world;
uniform float u_spacing;
uniform vec3 u_centre;
uniform float u_radius;

layout(location = 0) out vec4 o_colour;

float lines(vec2 p, float spacing) {
    vec2 g = p / spacing;
    vec2 w = fwidth(g);
    vec2 a = abs(fract(g - 0.5) - 0.5) / max(w, vec2(1e-6));
    return 1.0 - min(min(a.x, a.y), 1.0);
}

void main() {
    float minor = lines(v_world.xz, u_spacing);
    float major = lines(v_world.xz, u_spacing * 10.0);
    float fade = 1.0 - smoothstep(0.5 * u_radius, u_radius, length(v_world.xz - u_centre.xz));
    float a = max(minor * 0.25, major * 0.55) * fade;
    if (a <= 0.002) discard;
    vec3 rgb = major > 0.0 ? vec3(0.62, 0.66, 0.72) : vec3(0.45, 0.48, 0.52);
    o_colour = vec4(rgb * a, a);
}
