// voxel_lookup.cpp — leaf voxels read by descending from the root on the device (voxel_lookup.h).
#include "polyvox/voxel_state/voxel_lookup.h"

#include <stdexcept>
#include <string>
#include <unordered_map>

#include "polyvox/gpu/surface.h"

namespace pv {
namespace {

// The nodes of one lookup, each read from the Data Buffer once.
class NodeReader {
public:
    explicit NodeReader(const VoxelState& state) : state_(state) {}

    const pv_node& at(uint32_t n) {
        const auto found = nodes_.find(n);
        if (found != nodes_.end()) return found->second;
        pv_node node;
        state_.runtime().read(state_.data_buffer(), size_t{n} * sizeof(pv_node), sizeof(pv_node), &node);
        return nodes_.emplace(n, node).first->second;
    }

private:
    const VoxelState& state_;
    std::unordered_map<uint32_t, pv_node> nodes_;
};

[[noreturn]] void fail(uint32_t n, uint32_t level, const std::string& what) {
    throw std::runtime_error("sample_voxel: node " + std::to_string(n) + " (level " + std::to_string(level) +
                             ") " + what);
}

VoxelSample filled_sample(const pv_node& node, uint32_t n, uint32_t level) {
    VoxelSample s;
    s.filled = true;
    s.rgba = node.attr[PV_ATTR_COLOUR];
    s.colour = glm::vec4(pv_rgba8_channel(s.rgba, 0), pv_rgba8_channel(s.rgba, 1),
                         pv_rgba8_channel(s.rgba, 2), pv_rgba8_channel(s.rgba, 3));
    for (int k = 0; k < 3; ++k) s.surface[k] = node.surface[k];
    s.node = n;
    s.level = level;
    return s;
}

VoxelSample empty_sample(uint32_t n, uint32_t level) {
    VoxelSample s;
    s.node = n;
    s.level = level;
    return s;
}

VoxelSample descend(NodeReader& reader, uint32_t capacity, uint32_t root, uint32_t depth, glm::uvec3 v) {
    uint32_t n = root;
    for (uint32_t level = 0;; ++level) {
        if (n >= capacity)
            fail(n, level, "is past the Data Buffer's capacity (" + std::to_string(capacity) + " nodes)");
        const pv_node& node = reader.at(n);
        bool has_children = false;
        for (uint32_t c : node.child) has_children = has_children || c != PV_NONE;
        if (has_children && level == depth) fail(n, level, "is at the leaf level but has children");
        switch (node.meta) {
            case PV_META_EMPTY:
                if (has_children) fail(n, level, "is EMPTY but has children");
                return empty_sample(n, level);
            case PV_META_SOLID:
                if (has_children) fail(n, level, "is SOLID but has children");
                return filled_sample(node, n, level);
            case PV_META_MIXED: {
                if (level == depth) return empty_sample(n, level);
                // The octant of the voxel at the next level: bit (depth - level - 1) of each index.
                const uint32_t bit = depth - level - 1u;
                const uint32_t c =
                    ((v.x >> bit) & 1u) | (((v.y >> bit) & 1u) << 1) | (((v.z >> bit) & 1u) << 2);
                if (node.child[c] == PV_NONE) return empty_sample(PV_NONE, level + 1);
                n = node.child[c];
                continue;
            }
            case PV_META_FREE:
                fail(n, level, "is FREE but reachable from the root");
            default:
                fail(n, level, "has meta " + std::to_string(int(node.meta)) + ", which is no known value");
        }
    }
}

}  // namespace

std::vector<std::optional<VoxelSample>> sample_voxels(const VoxelState& state, SvoId svo,
                                                      std::span<const glm::ivec3> voxels) {
    const uint32_t root = state.root(svo);
    const uint32_t depth = state.depth(svo);
    const int64_t side = int64_t{1} << depth;
    NodeReader reader(state);
    std::vector<std::optional<VoxelSample>> out;
    out.reserve(voxels.size());
    for (const glm::ivec3& v : voxels) {
        if (v.x < 0 || v.y < 0 || v.z < 0 || v.x >= side || v.y >= side || v.z >= side) {
            out.push_back(std::nullopt);
            continue;
        }
        out.push_back(descend(reader, state.capacity(), root, depth, glm::uvec3(v)));
    }
    return out;
}

std::optional<VoxelSample> sample_voxel(const VoxelState& state, SvoId svo, glm::ivec3 voxel) {
    return sample_voxels(state, svo, std::span<const glm::ivec3>(&voxel, 1)).front();
}

}  // namespace pv
