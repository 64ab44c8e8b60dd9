#include "polyvox/voxel_state/content_bounds.h"

#include <vector>

namespace pv {
namespace {

struct Cell {
    uint32_t node;
    glm::uvec3 origin;  // in units of this level's cells
};

}  // namespace

std::optional<ContentBox> content_bounds(const VoxelState& state, SvoId svo) {
    const uint32_t depth = state.depth(svo);
    std::vector<Cell> level{{state.root(svo), glm::uvec3(0)}};
    std::vector<pv_node> nodes = state.read_nodes({level[0].node});
    // Solid cells end the descent where they are; mixed ones are opened, or taken whole at the
    // last level read.
    glm::uvec3 lo(~0u), hi(0u);
    auto take = [&](const Cell& c, uint32_t cell) {
        lo = glm::min(lo, c.origin * cell);
        hi = glm::max(hi, (c.origin + 1u) * cell);
    };
    for (int l = 0;; ++l) {
        std::vector<Cell> next;
        std::vector<size_t> mixed;
        const uint32_t cell = 1u << (depth - uint32_t(l));  // leaf voxels per cell of level l
        for (size_t i = 0; i < level.size(); ++i) {
            const pv_node& n = nodes[i];
            if (n.meta == PV_META_EMPTY || n.meta == PV_META_FREE) continue;
            if (n.meta != PV_META_MIXED) {
                take(level[i], cell);
                continue;
            }
            mixed.push_back(i);
            for (uint32_t c = 0; c < 8; ++c)
                if (n.child[c] != PV_NONE)
                    next.push_back({n.child[c],
                                    level[i].origin * 2u + glm::uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u)});
        }
        const bool last = l >= kContentBoundsLevels || uint32_t(l) + 1 > depth || next.empty() ||
                          next.size() > kContentBoundsNodes;
        if (last) {
            for (size_t i : mixed) take(level[i], cell);
            if (lo.x > hi.x) return std::nullopt;
            return ContentBox{glm::vec3(lo), glm::vec3(hi)};
        }
        std::vector<uint32_t> indices;
        indices.reserve(next.size());
        for (const Cell& c : next) indices.push_back(c.node);
        nodes = state.read_nodes(indices);
        level = std::move(next);
    }
}

}  // namespace pv
