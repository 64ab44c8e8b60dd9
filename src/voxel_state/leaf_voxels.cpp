// leaf_voxels.cpp — filled leaf voxels and node counts of one SVO from a snapshot (leaf_voxels.h).
#include "polyvox/voxel_state/leaf_voxels.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pv {
namespace {

class Walker {
public:
    Walker(const VoxelStateSnapshot& s, uint32_t depth)
        : s_(s), depth_(depth), seen_(s.nodes.size(), false) {}

    void visit(uint32_t n, uint32_t level, uint32_t x, uint32_t y, uint32_t z) {
        if (seen_[n]) fail(n, level, "is reached twice (a cycle or a shared node)");
        seen_[n] = true;
        const pv_node& node = s_.nodes[n];
        bool has_children = false;
        for (uint32_t c : node.child) {
            if (c == PV_NONE) continue;
            has_children = true;
            if (c >= s_.nodes.size())
                fail(n, level,
                     "has child index " + std::to_string(c) + ", out of range (" +
                         std::to_string(s_.nodes.size()) + " nodes)");
        }
        if (has_children && level == depth_) fail(n, level, "is at the leaf level but has children");
        switch (node.meta) {
            case PV_META_EMPTY:
                if (has_children) fail(n, level, "is EMPTY but has children");
                return;
            case PV_META_SOLID:
                if (has_children) fail(n, level, "is SOLID but has children");
                fill(node, x, y, z, 1u << (depth_ - level));
                return;
            case PV_META_MIXED: {
                const uint32_t half = level < depth_ ? 1u << (depth_ - level - 1u) : 0u;
                for (uint32_t c = 0; c < 8; ++c)
                    if (node.child[c] != PV_NONE)
                        visit(node.child[c], level + 1, x + (c & 1u) * half, y + ((c >> 1) & 1u) * half,
                              z + ((c >> 2) & 1u) * half);
                return;
            }
            case PV_META_FREE:
                fail(n, level, "is FREE but reachable from the root");
            default:
                fail(n, level, "has meta " + std::to_string(int(node.meta)) + ", which is no known value");
        }
    }

    std::vector<LeafVoxel> take() { return std::move(out_); }

private:
    [[noreturn]] void fail(uint32_t n, uint32_t level, const std::string& what) const {
        throw std::runtime_error("leaf_voxels: node " + std::to_string(n) + " (level " +
                                 std::to_string(level) + ") " + what);
    }

    void fill(const pv_node& node, uint32_t x, uint32_t y, uint32_t z, uint32_t size) {
        const uint32_t rgba = node.attr[PV_ATTR_COLOUR];
        for (uint32_t i = x; i < x + size; ++i)
            for (uint32_t j = y; j < y + size; ++j)
                for (uint32_t k = z; k < z + size; ++k)
                    out_.push_back(
                        LeafVoxel{i, j, k, rgba, {node.surface[0], node.surface[1], node.surface[2]}});
    }

    const VoxelStateSnapshot& s_;
    uint32_t depth_;
    std::vector<bool> seen_;
    std::vector<LeafVoxel> out_;
};

void check_root(const VoxelStateSnapshot& s, uint32_t root) {
    if (root >= s.nodes.size())
        throw std::out_of_range("root " + std::to_string(root) + " is out of range (" +
                                std::to_string(s.nodes.size()) + " nodes)");
}

}  // namespace

std::vector<LeafVoxel> leaf_voxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth) {
    check_root(s, root);
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        throw std::out_of_range("depth " + std::to_string(depth) + " is outside " +
                                std::to_string(PV_MIN_DEPTH) + ".." + std::to_string(PV_MAX_DEPTH));
    Walker walker(s, depth);
    walker.visit(root, 0, 0, 0, 0);
    std::vector<LeafVoxel> out = walker.take();
    // Children are visited in octant order (x fastest), so the walk is not already (i, j, k) order.
    std::sort(out.begin(), out.end(), [](const LeafVoxel& a, const LeafVoxel& b) {
        if (a.i != b.i) return a.i < b.i;
        if (a.j != b.j) return a.j < b.j;
        return a.k < b.k;
    });
    return out;
}

uint64_t count_tree_nodes(const VoxelStateSnapshot& s, uint32_t root) {
    check_root(s, root);
    std::vector<bool> seen(s.nodes.size(), false);
    std::vector<uint32_t> stack{root};
    seen[root] = true;
    uint64_t count = 0;
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        ++count;
        for (uint32_t c : s.nodes[n].child) {
            if (c == PV_NONE) continue;
            if (c >= s.nodes.size())
                throw std::out_of_range("node " + std::to_string(n) + " has child index " +
                                        std::to_string(c) + ", out of range (" +
                                        std::to_string(s.nodes.size()) + " nodes)");
            if (seen[c])
                throw std::runtime_error("node " + std::to_string(c) + " is reached twice from root " +
                                         std::to_string(root) + " (a cycle or a shared node)");
            seen[c] = true;
            stack.push_back(c);
        }
    }
    return count;
}

}  // namespace pv
