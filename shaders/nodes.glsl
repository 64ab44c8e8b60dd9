// nodes.glsl — reading the SSBO copy of the Data Buffer (layout: include/polyvox/gpu/node_layout.h).
// The copy is bound as PV_DATA_CHUNKS ranges of u_chunk_nodes nodes each, because one SSBO block
// may not be larger than GL_MAX_SHADER_STORAGE_BLOCK_SIZE. The host defines PV_DATA_CHUNKS.
//
// A node is located once (node_ref: its range and first word, found by comparisons, no integer
// division: llvmpipe runs a vector udiv lane by lane) and its words are then read with
// node_read(ref, word). With one range (PV_DATA_CHUNKS == 1) there is no range test at all.

#define PV_NODE_WORDS uint(PV_NODE_SIZE / 4)
#define PV_CHILD_WORD uint(PV_NODE_OFFSET_CHILD / 4)
#define PV_COLOUR_WORD uint(PV_NODE_OFFSET_ATTR / 4 + PV_ATTR_COLOUR)
#define PV_COVERAGE_WORD uint(PV_NODE_OFFSET_ATTR / 4 + PV_ATTR_COVERAGE)

layout(std430, binding = PV_BINDING_NODES_0) readonly restrict buffer Nodes0 { uint nodes0[]; };
#if PV_DATA_CHUNKS > 1
layout(std430, binding = PV_BINDING_NODES_0 + 1) readonly restrict buffer Nodes1 { uint nodes1[]; };
#endif
#if PV_DATA_CHUNKS > 2
layout(std430, binding = PV_BINDING_NODES_0 + 2) readonly restrict buffer Nodes2 { uint nodes2[]; };
#endif
#if PV_DATA_CHUNKS > 3
layout(std430, binding = PV_BINDING_NODES_0 + 3) readonly restrict buffer Nodes3 { uint nodes3[]; };
#endif
layout(std430, binding = PV_BINDING_HEADS) readonly restrict buffer Heads { uint heads[]; };

uniform uint u_chunk_nodes;

// x: the node's first word inside its range; y: the range (0 .. PV_DATA_CHUNKS - 1).
uvec2 node_ref(uint node) {
#if PV_DATA_CHUNKS == 1
    return uvec2(node * PV_NODE_WORDS, 0u);
#else
    uint chunk = 0u;
    if (node >= u_chunk_nodes) chunk = 1u;
#if PV_DATA_CHUNKS > 2
    if (node >= 2u * u_chunk_nodes) chunk = 2u;
#endif
#if PV_DATA_CHUNKS > 3
    if (node >= 3u * u_chunk_nodes) chunk = 3u;
#endif
    return uvec2((node - chunk * u_chunk_nodes) * PV_NODE_WORDS, chunk);
#endif
}

uint node_read(uvec2 ref, uint word) {
    uint i = ref.x + word;
#if PV_DATA_CHUNKS == 1
    return nodes0[i];
#else
    if (ref.y == 0u) return nodes0[i];
#if PV_DATA_CHUNKS > 2
    if (ref.y == 2u) return nodes2[i];
#endif
#if PV_DATA_CHUNKS > 3
    if (ref.y == 3u) return nodes3[i];
#endif
    return nodes1[i];
#endif
}

uint node_word(uint node, uint word) { return node_read(node_ref(node), word); }
