// nodes.glsl — reading the GL copy of the Data Buffer (layout: include/polyvox/gpu/node_layout.h).
//
// The copy is read as buffer textures of RGBA32UI texels: a 48-byte node is three texels, texel 0
// holding word 0 (meta, surface) and the three attributes, texels 1 and 2 the eight child
// indices. One fetch brings a node's meta, colour and coverage, or four of its children. On
// llvmpipe a texel fetch is an unrolled gather, where an SSBO read with a per-lane index was a
// loop over the lanes with a bounds test in each (docs/renderer.md, "What the trace costs").
//
// The copy is bound as PV_DATA_CHUNKS ranges of u_chunk_nodes nodes each, because one buffer
// texture may not hold more than GL_MAX_TEXTURE_BUFFER_SIZE texels. The host defines
// PV_DATA_CHUNKS; with one range (the usual case) there is no range test at all.

#define PV_NODE_TEXELS uint(PV_NODE_SIZE / 16)
#define PV_CHILD_TEXEL uint(PV_NODE_OFFSET_CHILD / 16)  // children 0-3; 4-7 in the next texel
// Words of texel 0 (word 0 is meta and surface).
#define PV_COLOUR_WORD (PV_NODE_OFFSET_ATTR / 4 + PV_ATTR_COLOUR)
#define PV_COVERAGE_WORD (PV_NODE_OFFSET_ATTR / 4 + PV_ATTR_COVERAGE)

layout(binding = PV_BINDING_NODES_0) uniform usamplerBuffer nodes0;
#if PV_DATA_CHUNKS > 1
layout(binding = PV_BINDING_NODES_0 + 1) uniform usamplerBuffer nodes1;
#endif
#if PV_DATA_CHUNKS > 2
layout(binding = PV_BINDING_NODES_0 + 2) uniform usamplerBuffer nodes2;
#endif
#if PV_DATA_CHUNKS > 3
layout(binding = PV_BINDING_NODES_0 + 3) uniform usamplerBuffer nodes3;
#endif
layout(std430, binding = PV_BINDING_HEADS) readonly restrict buffer Heads { uint heads[]; };

uniform uint u_chunk_nodes;

// Texel `t` (0, 1 or 2) of node `node`. The range is found by comparisons, not by an integer
// division (llvmpipe runs a vector udiv lane by lane).
uvec4 node_texel(uint node, uint t) {
#if PV_DATA_CHUNKS == 1
    return texelFetch(nodes0, int(node * PV_NODE_TEXELS + t));
#else
    uint chunk = 0u;
    if (node >= u_chunk_nodes) chunk = 1u;
#if PV_DATA_CHUNKS > 2
    if (node >= 2u * u_chunk_nodes) chunk = 2u;
#endif
#if PV_DATA_CHUNKS > 3
    if (node >= 3u * u_chunk_nodes) chunk = 3u;
#endif
    int i = int((node - chunk * u_chunk_nodes) * PV_NODE_TEXELS + t);
    if (chunk == 0u) return texelFetch(nodes0, i);
#if PV_DATA_CHUNKS > 2
    if (chunk == 2u) return texelFetch(nodes2, i);
#endif
#if PV_DATA_CHUNKS > 3
    if (chunk == 3u) return texelFetch(nodes3, i);
#endif
    return texelFetch(nodes1, i);
#endif
}

// Child `c` (0..7) of `node`: one fetch of the texel holding it.
uint node_child(uint node, uint c) {
    uvec4 four = node_texel(node, PV_CHILD_TEXEL + (c >> 2));
    uint k = c & 3u;
    return k == 0u ? four.x : (k == 1u ? four.y : (k == 2u ? four.z : four.w));
}
