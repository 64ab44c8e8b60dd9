// layer_blocks.cpp — filled blocks of a compacted SVO by a walk over its nodes (layer_blocks.h).
#include "layer_blocks.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace pv::interchange {
namespace {

bool has_children(const pv_node& n) {
    return std::any_of(std::begin(n.child), std::end(n.child), [](uint32_t c) { return c != PV_NONE; });
}

const pv_node& node_at(const std::vector<pv_node>& nodes, uint32_t n) {
    if (n >= nodes.size())
        throw std::runtime_error("layer nodes: child index " + std::to_string(n) + " is out of range (" +
                                 std::to_string(nodes.size()) + " nodes)");
    return nodes[n];
}

// Calls visit(node, level l, origin and side in units of `stop`'s voxels) for every node down to
// `stop`, children only below MIXED nodes. `side` is 2^(stop - l): at most 2^20.
template <class Visit>
void walk(const std::vector<pv_node>& nodes, uint32_t n, uint32_t l, uint32_t stop, glm::u64vec3 origin,
          uint64_t side, Visit& visit) {
    const pv_node& node = node_at(nodes, n);
    visit(node, l, origin, side);
    if (node.meta != PV_META_MIXED || l == stop) return;
    const uint64_t half = side / 2;
    for (uint32_t c = 0; c < 8; ++c)
        if (node.child[c] != PV_NONE)
            walk(nodes, node.child[c], l + 1, stop,
                 origin + glm::u64vec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u) * half, half, visit);
}

void check_level(uint32_t depth, uint32_t level) {
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH || level > depth)
        throw std::out_of_range("layer nodes: level " + std::to_string(level) + " of depth " +
                                std::to_string(depth) + " is out of range");
}

}  // namespace

void for_each_block(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level,
                    const std::function<void(const VoxelBlock&)>& visit) {
    check_level(depth, level);
    if (nodes.empty()) return;
    auto emit = [&](const pv_node& node, uint32_t l, glm::u64vec3 origin, uint64_t side) {
        const bool solid = node.meta == PV_META_SOLID;
        const bool summary = l == level && node.meta == PV_META_MIXED && has_children(node);
        if (solid || summary) visit(VoxelBlock{origin, side, node.attr[PV_ATTR_COLOUR]});
    };
    walk(nodes, 0, 0, level, glm::u64vec3(0), uint64_t{1} << level, emit);
}

uint64_t count_voxels(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level) {
    constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
    uint64_t count = 0;
    for_each_block(nodes, depth, level, [&](const VoxelBlock& b) {
        const uint64_t v = b.side * b.side * b.side;  // side <= 2^20: no overflow
        count = count > kMax - v ? kMax : count + v;
    });
    return count;
}

uint32_t finest_detail_level(const std::vector<pv_node>& nodes, uint32_t depth) {
    check_level(depth, depth);
    uint32_t deepest = 1;
    auto note = [&](const pv_node& node, uint32_t l, glm::u64vec3, uint64_t) {
        if (node.meta == PV_META_MIXED && has_children(node)) deepest = std::max(deepest, l + 1);
    };
    if (!nodes.empty()) walk(nodes, 0, 0, depth, glm::u64vec3(0), uint64_t{1} << depth, note);
    return std::min(deepest, depth);
}

std::optional<BlockBox> block_bounds(const std::vector<pv_node>& nodes, uint32_t depth, uint32_t level) {
    std::optional<BlockBox> box;
    for_each_block(nodes, depth, level, [&](const VoxelBlock& b) {
        const glm::u64vec3 hi = b.origin + b.side;
        if (!box) box = BlockBox{b.origin, hi};
        box->lo = glm::min(box->lo, b.origin);
        box->hi = glm::max(box->hi, hi);
    });
    return box;
}

std::string nothing_to_export(const std::string& path, bool include_hidden, bool hidden_with_voxels) {
    return path + ": nothing to export: no " + (include_hidden ? "" : "visible ") +
           "layer has filled voxels" +
           (hidden_with_voxels ? " (hidden layers do: --hidden exports them)" : "");
}

}  // namespace pv::interchange
