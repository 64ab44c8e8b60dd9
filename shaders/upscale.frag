#version 450 core
// upscale.frag — the cone trace drawn into a smaller target (adaptive resolution,
// docs/renderer.md), brought to the eye's viewport: colour filtered linearly (it is premultiplied,
// so filtering it is exact compositing arithmetic), blended ONE, ONE_MINUS_SRC_ALPHA over what is
// there as the trace itself would have been; depth from the nearest texel. A pixel at the edge of
// the painting whose nearest texel is background still shows some of it: it gets a depth just
// short of the far plane, so it passes the depth test against a cleared eye and everything else
// stays in front of it. (The nearest of the four texels the filter reads would be exact, but a
// gather of a depth texture costs llvmpipe more than the whole trace at the smallest scale.)

layout(binding = 0) uniform sampler2D u_colour;
layout(binding = 1) uniform sampler2D u_depth;

uniform vec4 u_dest;     // the eye's viewport: x, y, width, height (pixels)
uniform vec2 u_source;   // the traced image's size (texels), at the target's corner
uniform vec2 u_texture;  // the target's size (texels)

layout(location = 0) out vec4 o_colour;

void main() {
    vec2 p = (gl_FragCoord.xy - u_dest.xy) / u_dest.zw * u_source;
    // Stay inside the traced image: the target is larger than it, and its border is stale.
    p = clamp(p, vec2(0.5), u_source - 0.5);
    vec2 uv = p / u_texture;
    vec4 c = texture(u_colour, uv);
    if (c.a <= 0.0) discard;
    float z = texelFetch(u_depth, ivec2(p), 0).r;
    // 1 - 2^-20: below 1 in a 24-bit depth buffer too.
    gl_FragDepth = z < 1.0 ? z : 0.99999905;
    o_colour = c;
}
