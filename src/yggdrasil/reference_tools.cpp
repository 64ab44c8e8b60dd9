// reference_tools.cpp — the CPU reference of the built-in tools (reference_tools.h).
#include "polyvox/yggdrasil/reference_tools.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "polyvox/gpu/surface.h"
#include "polyvox/gpu/swept_tip.h"

namespace pv::reference {
namespace {

// Voxel index range [lo, hi] along one axis whose centres may be inside, clipped to the grid. The
// range is one voxel wider than the prepared bounds on each side, so the result never depends on
// how the bounds were rounded: which voxels change is decided by pv_swept_contains() alone.
struct AxisRange {
    int64_t lo, hi;
    bool empty() const { return lo > hi; }
};

AxisRange axis_range(float bmin, float bmax, uint32_t side) {
    if (!(bmin <= bmax)) return {0, -1};  // the empty bounds of a weight-0 tip
    const double top = static_cast<double>(side) - 1.0;
    const double lo = std::clamp(std::ceil(static_cast<double>(bmin) - 1.5), 0.0, top + 1.0);
    const double hi = std::clamp(std::floor(static_cast<double>(bmax) + 0.5), -1.0, top);
    return {static_cast<int64_t>(lo), static_cast<int64_t>(hi)};
}

float centre(int64_t index) { return static_cast<float>(index) + 0.5f; }

uint32_t u32(int64_t v) { return static_cast<uint32_t>(v); }

// The strength of smooth and move at a point (reference_tools.h, "falloff"): the weight times
// 1 - falloff r2, r2 the squared distance to the segment's nearest point in the tip's unit-shape
// space, clamped to 1. Written out here rather than taken from tool_api.clh; the float
// operations are the kernels' own, one by one, so that both round alike.
float falloff_strength(const pv_stroke& s, float x, float y, float z, float falloff) {
    const float d[3] = {x - s.p0[0], y - s.p0[1], z - s.p0[2]};
    float v[3], u[3];
    for (int r = 0; r < 3; ++r) {
        v[r] = s.axes[r][0] * d[0] + s.axes[r][1] * d[1] + s.axes[r][2] * d[2];
        u[r] = v[r] * s.axes[r][3];
    }
    float t = 0.0f;  // the nearest point's segment parameter, the ends decided by comparison
    if (s.ab_unit[3] > 0.0f) {
        const float along = u[0] * s.ab_unit[0] + u[1] * s.ab_unit[1] + u[2] * s.ab_unit[2];
        if (along >= s.ab_unit[3])
            t = 1.0f;
        else if (along > 0.0f)
            t = std::min(std::max(along / s.ab_unit[3], 0.0f), 1.0f);
    }
    float r2 = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const float g = (v[k] - t * s.ab_axes[k]) * s.axes[k][3];
        r2 += g * g;
    }
    const float k = std::min(std::max(falloff, 0.0f), 1.0f);
    return s.weight * (1.0f - k * std::min(r2, 1.0f));
}

}  // namespace

std::optional<uint32_t> ReferenceSvo::face_neighbour_mean(int64_t i, int64_t j, int64_t k) const {
    const int64_t offsets[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    const int64_t last = static_cast<int64_t>(side()) - 1;
    uint32_t count = 0;
    uint32_t sum[4] = {0, 0, 0, 0};
    for (const auto& o : offsets) {
        const int64_t ni = i + o[0], nj = j + o[1], nk = k + o[2];
        if (ni < 0 || nj < 0 || nk < 0 || ni > last || nj > last || nk > last) continue;  // outside is empty
        const auto it = voxels_.find(VoxelKey{u32(ni), u32(nj), u32(nk)});
        if (it == voxels_.end()) continue;
        ++count;
        for (int c = 0; c < 4; ++c) sum[c] += (it->second.rgba >> (8 * c)) & 0xFFu;
    }
    if (count == 0) return std::nullopt;
    uint32_t mean = 0;
    for (int c = 0; c < 4; ++c) mean |= ((sum[c] + count / 2) / count) << (8 * c);
    return mean;
}

size_t VoxelKeyHash::operator()(const VoxelKey& key) const noexcept {
    // splitmix64's finaliser over the three 20-bit coordinates.
    uint64_t x = (static_cast<uint64_t>(key.i) << 42) ^ (static_cast<uint64_t>(key.j) << 21) ^ key.k;
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return static_cast<size_t>(x);
}

std::optional<WeightMode> tool_weight_mode(const std::string& tool) {
    if (tool == "add" || tool == "remove" || tool == "inflate" || tool == "flatten")
        return WeightMode::kScalesTip;
    if (tool == "paint" || tool == "smooth" || tool == "buildup" || tool == "move")
        return WeightMode::kStrength;
    return std::nullopt;
}

std::optional<uint32_t> ReferenceSvo::find(int64_t i, int64_t j, int64_t k) const {
    const int64_t last = static_cast<int64_t>(side()) - 1;
    if (i < 0 || j < 0 || k < 0 || i > last || j > last || k > last) return std::nullopt;  // outside is empty
    const auto it = voxels_.find(VoxelKey{u32(i), u32(j), u32(k)});
    if (it == voxels_.end()) return std::nullopt;
    return it->second.rgba;
}

std::optional<uint32_t> ReferenceSvo::smoothed(int64_t i, int64_t j, int64_t k, float strength) const {
    // The binomial weights 1 4 6 4 1 along each axis: 4096 in all.
    const uint32_t weights[5] = {1, 4, 6, 4, 1};
    uint32_t filled = 0;
    uint32_t sum[4] = {0, 0, 0, 0};
    for (int64_t di = -2; di <= 2; ++di)
        for (int64_t dj = -2; dj <= 2; ++dj)
            for (int64_t dk = -2; dk <= 2; ++dk) {
                const std::optional<uint32_t> rgba = find(i + di, j + dj, k + dk);
                if (!rgba) continue;
                const uint32_t w = weights[di + 2] * weights[dj + 2] * weights[dk + 2];
                filled += w;
                for (int c = 0; c < 4; ++c) sum[c] += w * ((*rgba >> (8 * c)) & 0xFFu);
            }
    const std::optional<uint32_t> own = find(i, j, k);
    // New occupancy o + (filled / 4096 - o) strength, kept when at least one half.
    const bool keep = own ? static_cast<float>(4096u - filled) * strength <= 2048.0f
                          : static_cast<float>(filled) * strength >= 2048.0f;
    if (!keep) return std::nullopt;
    uint32_t mean = 0;
    for (int c = 0; c < 4; ++c) mean |= ((sum[c] + filled / 2) / filled) << (8 * c);
    return pv_blend_rgba8(own ? *own : mean, mean, strength);
}

ReferenceSvo::ReferenceSvo(uint32_t depth) : depth_(depth) {
    if (depth < PV_MIN_DEPTH || depth > PV_MAX_DEPTH)
        throw std::invalid_argument("ReferenceSvo depth " + std::to_string(depth) + " is outside " +
                                    std::to_string(PV_MIN_DEPTH) + ".." + std::to_string(PV_MAX_DEPTH));
}

void ReferenceSvo::check_key(uint32_t i, uint32_t j, uint32_t k) const {
    if (i >= side() || j >= side() || k >= side())
        throw std::out_of_range("voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                                std::to_string(k) + ") is outside the grid of side " +
                                std::to_string(side()));
}

std::optional<uint32_t> ReferenceSvo::get(uint32_t i, uint32_t j, uint32_t k) const {
    check_key(i, j, k);
    const auto it = voxels_.find(VoxelKey{i, j, k});
    if (it == voxels_.end()) return std::nullopt;
    return it->second.rgba;
}

void ReferenceSvo::set(uint32_t i, uint32_t j, uint32_t k, uint32_t rgba) {
    check_key(i, j, k);
    voxels_[VoxelKey{i, j, k}] = Voxel{rgba};
}

void ReferenceSvo::erase(uint32_t i, uint32_t j, uint32_t k) {
    check_key(i, j, k);
    voxels_.erase(VoxelKey{i, j, k});
}

std::vector<ReferenceVoxel> ReferenceSvo::sorted_voxels() const {
    std::vector<ReferenceVoxel> out;
    out.reserve(voxels_.size());
    for (const auto& [key, voxel] : voxels_) out.push_back(ReferenceVoxel{key.i, key.j, key.k, voxel.rgba});
    std::sort(out.begin(), out.end());
    return out;
}

ReferenceStats ReferenceSvo::apply(const std::string& tool, pv_stroke stroke) {
    const std::optional<WeightMode> mode = tool_weight_mode(tool);
    if (!mode)
        throw StrokeError("unknown tool \"" + tool +
                          "\" (the reference knows add, remove, paint, smooth, inflate, "
                          "buildup, flatten, move)");
    stroke.root = 0;
    stroke.depth = depth_;
    prepare_stroke(stroke, *mode);

    ReferenceStats stats;
    const AxisRange rx = axis_range(stroke.bounds_min[0], stroke.bounds_max[0], side());
    const AxisRange ry = axis_range(stroke.bounds_min[1], stroke.bounds_max[1], side());
    const AxisRange rz = axis_range(stroke.bounds_min[2], stroke.bounds_max[2], side());
    if (rx.empty() || ry.empty() || rz.empty()) return stats;

    const uint32_t colour = pv_pack_rgba8(stroke.colour);
    const float weight = stroke.weight;
    enum class Kind { kAdd, kRemove, kPaint, kSmooth, kInflate, kBuildup, kFlatten, kMove };
    const Kind kind = tool == "add"       ? Kind::kAdd
                      : tool == "remove"  ? Kind::kRemove
                      : tool == "paint"   ? Kind::kPaint
                      : tool == "inflate" ? Kind::kInflate
                      : tool == "buildup" ? Kind::kBuildup
                      : tool == "flatten" ? Kind::kFlatten
                      : tool == "move"    ? Kind::kMove
                                          : Kind::kSmooth;
    if (kind == Kind::kMove) {
        const int64_t lo[3] = {rx.lo, ry.lo, rz.lo}, hi[3] = {rx.hi, ry.hi, rz.hi};
        return move(stroke, lo, hi);
    }
    // flatten's plane: through p1, normal = the tip's z axis (row 2 of R^T, as prepared).
    const float plane_n[3] = {stroke.axes[2][0], stroke.axes[2][1], stroke.axes[2][2]};
    // smooth reads the state before the stroke: its results wait here until every voxel is done.
    std::vector<std::pair<VoxelKey, std::optional<uint32_t>>> pending;
    if (kind == Kind::kAdd) {
        // At most the box's voxels are added: reserve once instead of rehashing as the map grows.
        const uint64_t box =
            uint64_t(rx.hi - rx.lo + 1) * uint64_t(ry.hi - ry.lo + 1) * uint64_t(rz.hi - rz.lo + 1);
        voxels_.reserve(voxels_.size() + static_cast<size_t>(std::min<uint64_t>(box, uint64_t{1} << 20)));
    }

    for (int64_t i = rx.lo; i <= rx.hi; ++i) {
        for (int64_t j = ry.lo; j <= ry.hi; ++j) {
            for (int64_t k = rz.lo; k <= rz.hi; ++k) {
                ++stats.visited;
                if (!pv_swept_contains(&stroke, centre(i), centre(j), centre(k))) continue;
                ++stats.inside;
                const VoxelKey key{u32(i), u32(j), u32(k)};
                if (kind == Kind::kAdd) {
                    voxels_[key] = Voxel{colour};
                    ++stats.written;
                } else if (kind == Kind::kRemove) {
                    voxels_.erase(key);
                    ++stats.written;
                } else if (kind == Kind::kInflate || kind == Kind::kBuildup) {
                    if (voxels_.count(key) != 0) continue;  // only empty voxels grow
                    const std::optional<uint32_t> mean = face_neighbour_mean(i, j, k);
                    if (!mean) continue;
                    pending.emplace_back(
                        key, kind == Kind::kInflate ? *mean : pv_blend_rgba8(*mean, colour, weight));
                    ++stats.written;
                } else if (kind == Kind::kFlatten) {
                    // The same float expression, in the same order, as kernels/tools/flatten.cl.
                    const float d =
                        ((centre(i) - stroke.p1[0]) * plane_n[0] + (centre(j) - stroke.p1[1]) * plane_n[1]) +
                        (centre(k) - stroke.p1[2]) * plane_n[2];
                    if (d > 0.0f)
                        voxels_.erase(key);
                    else
                        voxels_.try_emplace(key, Voxel{colour});  // filled voxels keep their colour
                    ++stats.written;
                } else if (kind == Kind::kPaint) {
                    const auto it = voxels_.find(key);
                    if (it == voxels_.end()) continue;
                    it->second.rgba = pv_blend_rgba8(it->second.rgba, colour, weight);
                    ++stats.written;
                } else {
                    const float strength =
                        falloff_strength(stroke, centre(i), centre(j), centre(k), stroke.params[0]);
                    pending.emplace_back(key, smoothed(i, j, k, strength));
                    ++stats.written;
                }
            }
        }
    }
    for (const auto& [key, result] : pending) {
        if (result)
            voxels_[key] = Voxel{*result};
        else
            voxels_.erase(key);
    }
    return stats;
}

ReferenceStats ReferenceSvo::move(const pv_stroke& stroke, const int64_t lo[3], const int64_t hi[3]) {
    ReferenceStats stats;
    const float d[3] = {stroke.p1[0] - stroke.p0[0], stroke.p1[1] - stroke.p0[1],
                        stroke.p1[2] - stroke.p0[2]};
    if (d[0] == 0.0f && d[1] == 0.0f && d[2] == 0.0f) return stats;  // a dab drags nothing
    // The tip at the segment's end: the same tip, as a dab at p1 (no segment left to sweep).
    pv_stroke end = stroke;
    for (int k = 0; k < 4; ++k) {
        end.p0[k] = stroke.p1[k];
        end.ab_axes[k] = end.ab_unit[k] = 0.0f;
    }
    const float side_f = static_cast<float>(side());
    std::vector<std::pair<VoxelKey, std::optional<uint32_t>>> pending;
    for (int64_t i = lo[0]; i <= hi[0]; ++i)
        for (int64_t j = lo[1]; j <= hi[1]; ++j)
            for (int64_t k = lo[2]; k <= hi[2]; ++k) {
                ++stats.visited;
                const float c[3] = {centre(i), centre(j), centre(k)};
                if (!pv_swept_contains(&end, c[0], c[1], c[2])) continue;
                ++stats.inside;
                const float a = falloff_strength(end, c[0], c[1], c[2], stroke.params[0]);
                float q[3];
                bool in_grid = true;
                for (int n = 0; n < 3; ++n) {
                    q[n] = c[n] - d[n] * a;
                    in_grid = in_grid && q[n] >= 0.0f && q[n] < side_f;
                }
                pending.emplace_back(VoxelKey{u32(i), u32(j), u32(k)},
                                     in_grid ? find(static_cast<int64_t>(std::floor(q[0])),
                                                    static_cast<int64_t>(std::floor(q[1])),
                                                    static_cast<int64_t>(std::floor(q[2])))
                                             : std::nullopt);
                ++stats.written;
            }
    for (const auto& [key, result] : pending) {
        if (result)
            voxels_[key] = Voxel{*result};
        else
            voxels_.erase(key);
    }
    return stats;
}

}  // namespace pv::reference
