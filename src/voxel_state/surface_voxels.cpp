// surface_voxels.cpp — the exposed surface of an SVO by tree walks (surface_voxels.h).
//
// A block is a SOLID node above the chosen level, or any filled node at it. Each of a block's six
// faces looks at the neighbouring cube of the block's size: the outside or an empty node exposes
// the whole face at once; a SOLID node hides it; a MIXED node splits the face into the four
// quarters that touch its near children, and each quarter asks again. So a face costs steps in
// proportion to how finely what lies against it is divided, never to its area.
#include "polyvox/voxel_state/surface_voxels.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace pv {
namespace {

constexpr uint32_t kOutside = PV_NONE - 1;  // covering(): the cube is outside the SVO

uint64_t saturating_add(uint64_t a, uint64_t b) {
    return a > std::numeric_limits<uint64_t>::max() - b ? std::numeric_limits<uint64_t>::max() : a + b;
}

const pv_node& node_at(const VoxelStateSnapshot& s, uint32_t n) {
    if (n >= s.nodes.size())
        throw std::runtime_error("surface_voxels: node index " + std::to_string(n) + " is out of range (" +
                                 std::to_string(s.nodes.size()) + " nodes)");
    return s.nodes[n];
}

bool has_children(const pv_node& n) {
    return std::any_of(std::begin(n.child), std::end(n.child), [](uint32_t c) { return c != PV_NONE; });
}

// Calls visit(node, level, origin in leaf units, size in leaf units) for every node of the tree
// down to `stop` (inclusive), children only below MIXED nodes.
template <class Visit>
void walk(const VoxelStateSnapshot& s, uint32_t n, uint32_t level, uint32_t stop, glm::i64vec3 origin,
          int64_t size, Visit& visit) {
    const pv_node& node = node_at(s, n);
    visit(node, level, origin, size);
    if (node.meta != PV_META_MIXED || level == stop) return;
    const int64_t half = size / 2;
    for (uint32_t c = 0; c < 8; ++c)
        if (node.child[c] != PV_NONE)
            walk(s, node.child[c], level + 1, stop,
                 origin + glm::i64vec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u) * half, half, visit);
}

LeafVoxel voxel(const pv_node& node, int64_t i, int64_t j, int64_t k) {
    return LeafVoxel{uint32_t(i),
                     uint32_t(j),
                     uint32_t(k),
                     node.attr[PV_ATTR_COLOUR],
                     {node.surface[0], node.surface[1], node.surface[2]}};
}

}  // namespace

SurfaceVoxels::SurfaceVoxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth, uint32_t level)
    : s_(s), root_(root), level_(std::min(level, depth)) {
    node_at(s, root);
    auto collect = [&](const pv_node& node, uint32_t l, glm::i64vec3 origin, int64_t size) {
        const bool filled = node.meta == PV_META_SOLID || (node.meta == PV_META_MIXED && has_children(node));
        if (!filled || (node.meta == PV_META_MIXED && l < level_)) return;
        blocks_.push_back({origin, size, uint32_t(&node - s_.nodes.data())});
    };
    walk(s, root, 0, level_, glm::i64vec3(0), int64_t{1} << level_, collect);
}

uint32_t SurfaceVoxels::covering(glm::i64vec3 origin, int64_t size, int64_t* covered_size) const {
    const int64_t extent = int64_t{1} << level_;
    for (int a = 0; a < 3; ++a)
        if (origin[a] < 0 || origin[a] + size > extent) return kOutside;
    uint32_t n = root_;
    glm::i64vec3 at(0);
    int64_t side = extent;
    for (;;) {
        const pv_node& node = node_at(s_, n);
        if (node.meta != PV_META_MIXED || side == size || side == 1) break;
        side /= 2;
        uint32_t c = 0;
        for (int a = 0; a < 3; ++a)
            if (origin[a] >= at[a] + side) {
                c |= 1u << a;
                at[a] += side;
            }
        n = node.child[c];
        if (n == PV_NONE) break;
    }
    *covered_size = side;
    return n;
}

template <class Emit>
void SurfaceVoxels::patches(const Block& b, int axis, int side, glm::i64vec3 origin, int64_t size,
                            Emit& emit) const {
    int64_t covered = 0;
    const uint32_t n = covering(origin, size, &covered);
    if (n == kOutside || n == PV_NONE) return emit(b, axis, side, origin, size);
    const pv_node& node = s_.nodes[n];
    if (node.meta == PV_META_SOLID) return;  // hidden
    if (node.meta != PV_META_MIXED || !has_children(node)) return emit(b, axis, side, origin, size);
    if (size == 1) return;  // a filled voxel at the chosen level
    // The four children against the face: the near half along the axis, both halves across it.
    const int64_t half = size / 2;
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (int q = 0; q < 4; ++q) {
        glm::i64vec3 o = origin;
        if (side == 0) o[axis] += half;  // the neighbour lies below: its high half touches the face
        if (q & 1) o[u] += half;
        if (q & 2) o[w] += half;
        patches(b, axis, side, o, half, emit);
    }
}

template <class Emit, class Done>
void SurfaceVoxels::for_each_exposed_patch(Emit&& emit, Done&& done) const {
    for (const Block& b : blocks_) {
        if (done()) return;
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                glm::i64vec3 o = b.origin;
                o[axis] += side ? b.size : -b.size;
                patches(b, axis, side, o, b.size, emit);
            }
    }
}

uint64_t SurfaceVoxels::exposed_faces(uint64_t stop_above) const {
    uint64_t faces = 0;
    for_each_exposed_patch(
        [&](const Block&, int, int, glm::i64vec3, int64_t size) {
            faces = saturating_add(faces, uint64_t(size) * uint64_t(size));
        },
        [&] { return faces > stop_above; });
    return faces;
}

std::vector<LeafVoxel> SurfaceVoxels::exposed_voxels() const {
    std::vector<LeafVoxel> out;
    for_each_exposed_patch(
        [&](const Block& b, int axis, int side, glm::i64vec3 origin, int64_t size) {
            const pv_node& node = s_.nodes[b.node];
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            glm::i64vec3 p;
            p[axis] = side ? b.origin[axis] + b.size - 1 : b.origin[axis];
            for (int64_t du = 0; du < size; ++du)
                for (int64_t dw = 0; dw < size; ++dw) {
                    p[u] = origin[u] + du;
                    p[w] = origin[w] + dw;
                    out.push_back(voxel(node, p.x, p.y, p.z));
                }
        },
        [] { return false; });
    const auto order = [](const LeafVoxel& a, const LeafVoxel& b) {
        return std::tie(a.i, a.j, a.k) < std::tie(b.i, b.j, b.k);
    };
    std::sort(out.begin(), out.end(), order);
    out.erase(std::unique(out.begin(), out.end(),
                          [](const LeafVoxel& a, const LeafVoxel& b) {
                              return a.i == b.i && a.j == b.j && a.k == b.k;
                          }),
              out.end());
    return out;
}

std::optional<LeafVoxel> SurfaceVoxels::at(int64_t i, int64_t j, int64_t k) const {
    int64_t covered = 0;
    const uint32_t n = covering({i, j, k}, 1, &covered);
    if (n == kOutside || n == PV_NONE) return std::nullopt;
    const pv_node& node = s_.nodes[n];
    if (node.meta == PV_META_SOLID || (node.meta == PV_META_MIXED && has_children(node)))
        return voxel(node, i, j, k);
    return std::nullopt;
}

uint32_t detail_level(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth) {
    uint32_t deepest = 1;
    auto note = [&](const pv_node& node, uint32_t level, glm::i64vec3, int64_t) {
        if (node.meta == PV_META_MIXED && has_children(node)) deepest = std::max(deepest, level + 1);
    };
    walk(s, root, 0, depth, glm::i64vec3(0), int64_t{1} << depth, note);
    return std::min(deepest, depth);
}

uint64_t count_filled_voxels(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth) {
    uint64_t count = 0;
    auto add = [&](const pv_node& node, uint32_t level, glm::i64vec3, int64_t) {
        if (node.meta != PV_META_SOLID) return;
        const uint32_t bits = 3 * (depth - level);
        count =
            saturating_add(count, bits >= 64 ? std::numeric_limits<uint64_t>::max() : uint64_t{1} << bits);
    };
    walk(s, root, 0, depth, glm::i64vec3(0), int64_t{1} << depth, add);
    return count;
}

std::optional<VoxelBox> filled_bounds(const VoxelStateSnapshot& s, uint32_t root, uint32_t depth) {
    std::optional<VoxelBox> box;
    auto grow = [&](const pv_node& node, uint32_t, glm::i64vec3 origin, int64_t size) {
        if (node.meta != PV_META_SOLID) return;
        const glm::dvec3 lo(origin), hi = glm::dvec3(origin) + double(size);
        if (!box) box = VoxelBox{lo, hi};
        box->lo = glm::min(box->lo, lo);
        box->hi = glm::max(box->hi, hi);
    };
    walk(s, root, 0, depth, glm::i64vec3(0), int64_t{1} << depth, grow);
    return box;
}

}  // namespace pv
