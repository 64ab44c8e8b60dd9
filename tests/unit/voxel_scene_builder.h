// voxel_scene_builder.h — scene layers made from a hand-written list of voxels, for the voxel
// export tests: a compacted node array (parents before children) that holds exactly those
// voxels, where a full octant of one colour is one SOLID node, as the Tool Executer's aggregate
// leaves it. Test code: it shares nothing with the exporters.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "polyvox/interchange/scene_file.h"

namespace pv::test {

struct PaintedVoxel {
    uint32_t i, j, k;
    uint32_t rgba;  // R in the lowest byte
};

// An opaque colour from sRGB bytes.
constexpr uint32_t rgb(uint32_t r, uint32_t g, uint32_t b) { return r | g << 8 | b << 16 | 0xFF000000u; }

inline pv_node make_node(uint8_t meta, uint32_t rgba) {
    pv_node n{};
    n.meta = meta;
    n.attr[PV_ATTR_COLOUR] = rgba;
    for (uint32_t& c : n.child) c = PV_NONE;
    return n;
}

namespace detail {

struct Cube {
    bool solid = false;
    uint32_t rgba = 0;
    std::array<std::unique_ptr<Cube>, 8> children;
};

inline std::unique_ptr<Cube> build(const std::vector<PaintedVoxel>& in, glm::uvec3 origin, uint32_t side) {
    if (in.empty()) return nullptr;
    auto cube = std::make_unique<Cube>();
    if (side == 1) {
        cube->solid = true;
        cube->rgba = in.back().rgba;
        return cube;
    }
    const uint32_t half = side / 2;
    std::array<std::vector<PaintedVoxel>, 8> parts;
    for (const PaintedVoxel& v : in) {
        const uint32_t c = uint32_t(v.i >= origin.x + half) | uint32_t(v.j >= origin.y + half) << 1 |
                           uint32_t(v.k >= origin.z + half) << 2;
        parts[c].push_back(v);
    }
    bool uniform = true;
    for (uint32_t c = 0; c < 8; ++c) {
        cube->children[c] =
            build(parts[c], origin + glm::uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u) * half, half);
        uniform = uniform && cube->children[c] && cube->children[c]->solid &&
                  cube->children[c]->rgba == cube->children[0]->rgba;
    }
    cube->rgba = in.front().rgba;  // a MIXED node's summary colour
    if (uniform) {
        cube->solid = true;
        for (auto& c : cube->children) c.reset();
    }
    return cube;
}

inline uint32_t emit(const Cube& cube, std::vector<pv_node>& nodes) {
    const auto at = uint32_t(nodes.size());
    nodes.push_back(make_node(cube.solid ? PV_META_SOLID : PV_META_MIXED, cube.rgba));
    for (uint32_t c = 0; c < 8; ++c)
        if (cube.children[c]) {
            const uint32_t child = emit(*cube.children[c], nodes);
            nodes[at].child[c] = child;
        }
    return at;
}

}  // namespace detail

// The nodes of an SVO of `depth` holding `voxels` (coordinates below 2^depth; a repeated voxel
// keeps its last colour). No voxels: a lone EMPTY root.
inline std::vector<pv_node> nodes_of(const std::vector<PaintedVoxel>& voxels, uint32_t depth) {
    std::vector<pv_node> nodes;
    const std::unique_ptr<detail::Cube> root = detail::build(voxels, glm::uvec3(0), 1u << depth);
    if (!root) return {make_node(PV_META_EMPTY, 0)};
    detail::emit(*root, nodes);
    return nodes;
}

inline interchange::SceneLayer layer_of(const std::string& name, const std::vector<PaintedVoxel>& voxels,
                                        uint32_t depth, float voxel_size = 0.01f,
                                        glm::vec3 position = glm::vec3(0.0f),
                                        glm::quat orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
    static uint32_t next_id = 1;
    interchange::SceneLayer l;
    l.layer.id = LayerId{next_id++};
    l.layer.name = name;
    l.layer.voxel_size = voxel_size;
    l.layer.position = position;
    l.layer.orientation = orientation;
    l.depth = depth;
    l.nodes = nodes_of(voxels, depth);
    return l;
}

}  // namespace pv::test
