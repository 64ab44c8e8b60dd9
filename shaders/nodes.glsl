// nodes.glsl — reading the SSBO copy of the Data Buffer (layout: include/polyvox/gpu/node_layout.h).
// The copy is bound as PV_DATA_CHUNKS ranges of u_chunk_nodes nodes each, because one SSBO block
// may not be larger than GL_MAX_SHADER_STORAGE_BLOCK_SIZE. The host defines PV_DATA_CHUNKS.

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

uint node_word(uint node, uint word) {
#if PV_DATA_CHUNKS == 1
    return nodes0[node * PV_NODE_WORDS + word];
#else
    uint chunk = node / u_chunk_nodes;
    uint i = (node - chunk * u_chunk_nodes) * PV_NODE_WORDS + word;
    if (chunk == 0u) return nodes0[i];
#if PV_DATA_CHUNKS > 2
    if (chunk == 2u) return nodes2[i];
#endif
#if PV_DATA_CHUNKS > 3
    if (chunk == 3u) return nodes3[i];
#endif
    return nodes1[i];
#endif
}
