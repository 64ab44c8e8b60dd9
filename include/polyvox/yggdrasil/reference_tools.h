// reference_tools.h — a plain C++ model of one SVO's leaf voxels and the built-in tools, for property
// tests against the Tool Executer and for benchmarks.
//
// The inside test and colour blending come from the shared headers (swept_tip.h, surface.h), so the
// model and the kernels agree on every voxel; the tools' own rules (the blur, the falloff, the
// drag) are written out again here, not shared with kernels/. Leaf voxel (i, j, k), 0 <= i, j, k < 2^depth,
// has its centre at (i + 0.5, j + 0.5, k + 0.5) and is "inside" a stroke when pv_swept_contains() says so
// there.
//
//   add     every inside voxel becomes filled with pv_pack_rgba8(colour), overwriting it
//   remove  every inside voxel becomes empty
//   paint   every inside, filled voxel gets pv_blend_rgba8(old, pv_pack_rgba8(colour), weight)
//   smooth  on the state before the stroke, for each inside voxel v: a = strength(v centre),
//           S = sum of w(di) w(dj) w(dk) over the filled voxels of v's 5x5x5 neighbourhood (outside
//           the grid is empty), w = 1 4 6 4 1 (4096 in all). v filled stays filled when
//           (4096 - S) a <= 2048, v empty fills when S a >= 2048 (float products); a v left filled
//           gets pv_blend_rgba8(v filled ? old : mean, mean, a), mean per channel
//           = (sum of w c over the filled voxels + S / 2) / S.
//   inflate on the state before the stroke: each inside, empty voxel with at least one filled face
//           neighbour (6 of them; outside the grid is empty) becomes filled with their mean colour
//           (per channel (sum + count / 2) / count). Filled voxels never change.
//   buildup the same voxels as inflate, filled with pv_blend_rgba8(mean, pv_pack_rgba8(colour), weight).
//   flatten d = ((ci - p1x) nx + (cj - p1y) ny) + (ck - p1z) nz, n = the tip's z axis (axes[2]),
//           c the voxel centre: an inside voxel with d > 0 becomes empty, one with d <= 0 filled
//           (an empty one with pv_pack_rgba8(colour), a filled one keeps its colour).
//
//   move    d = p1 - p0; a dab (d = 0) changes nothing. Every voxel whose centre c is inside the
//           tip at p1 alone takes the state, before the stroke, of voxel floor(c - d a) per axis
//           (float; outside the grid: empty), a = strength(c) measured from p1.
//
// strength(c) = weight * (1 - clamp(params[0], 0, 1) * min(r2, 1)), r2 the squared distance from c
// to the nearest point of the segment in the tip's unit-shape space, computed with the kernels'
// float operations in their order (tool_api.clh pv_falloff_strength; written out again here).
//
// add, remove, inflate and flatten scale the tip by the weight (WeightMode::kScalesTip); paint,
// smooth, buildup and move use it as strength (WeightMode::kStrength).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "polyvox/gpu/stroke.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv::reference {

struct VoxelKey {
    uint32_t i = 0, j = 0, k = 0;
    friend bool operator==(const VoxelKey&, const VoxelKey&) = default;
    friend auto operator<=>(const VoxelKey&, const VoxelKey&) = default;  // (i, j, k) order
};

struct VoxelKeyHash {
    size_t operator()(const VoxelKey& key) const noexcept;
};

struct Voxel {
    uint32_t rgba = 0;  // RGBA8, R in the lowest byte (surface.h)
    friend bool operator==(const Voxel&, const Voxel&) = default;
};

// One filled voxel, for sorted listings and comparisons.
struct ReferenceVoxel {
    uint32_t i = 0, j = 0, k = 0;
    uint32_t rgba = 0;
    friend bool operator==(const ReferenceVoxel&, const ReferenceVoxel&) = default;
    friend auto operator<=>(const ReferenceVoxel&, const ReferenceVoxel&) = default;
};

// The weight mode of a built-in tool, or nullopt for a name that is none of them.
std::optional<WeightMode> tool_weight_mode(const std::string& tool);

// What one apply() did.
struct ReferenceStats {
    uint64_t visited = 0;  // voxel centres tested (the stroke's bounds clipped to the grid)
    uint64_t inside = 0;   // of those, inside the swept tip
    uint64_t written = 0;  // voxels whose state or colour the tool set (inside voxels it acts on)
};

class ReferenceSvo {
public:
    // depth: PV_MIN_DEPTH..PV_MAX_DEPTH, else std::invalid_argument.
    explicit ReferenceSvo(uint32_t depth);

    uint32_t depth() const { return depth_; }
    uint32_t side() const { return 1u << depth_; }  // voxels along each axis

    // Applies a built-in tool ("add", "remove", "paint", "smooth", "inflate", "buildup", "flatten", "move")
    // to the stroke, whose given fields are filled; root and depth are set here and prepare_stroke() derives
    // the rest with the tool's weight mode. Throws StrokeError for an unknown tool or a refused stroke,
    // before anything changed.
    ReferenceStats apply(const std::string& tool, pv_stroke stroke);

    const std::unordered_map<VoxelKey, Voxel, VoxelKeyHash>& voxels() const { return voxels_; }
    size_t size() const { return voxels_.size(); }
    // Every filled voxel, sorted by (i, j, k).
    std::vector<ReferenceVoxel> sorted_voxels() const;

    // Direct access, for setting up tests. Keys outside the grid throw std::out_of_range.
    std::optional<uint32_t> get(uint32_t i, uint32_t j, uint32_t k) const;
    void set(uint32_t i, uint32_t j, uint32_t k, uint32_t rgba);
    void erase(uint32_t i, uint32_t j, uint32_t k);
    void clear() { voxels_.clear(); }

private:
    void check_key(uint32_t i, uint32_t j, uint32_t k) const;
    // The mean colour of the filled face neighbours of voxel (i, j, k), nullopt when none is filled.
    std::optional<uint32_t> face_neighbour_mean(int64_t i, int64_t j, int64_t k) const;
    // The colour of voxel (i, j, k), nullopt when it is empty or outside the grid.
    std::optional<uint32_t> find(int64_t i, int64_t j, int64_t k) const;
    // smooth's result for voxel (i, j, k) at strength a: its colour, or nullopt for empty.
    std::optional<uint32_t> smoothed(int64_t i, int64_t j, int64_t k, float strength) const;
    // move over the voxels lo..hi (inclusive, clipped to the grid) of a prepared stroke.
    ReferenceStats move(const pv_stroke& stroke, const int64_t lo[3], const int64_t hi[3]);

    uint32_t depth_;
    std::unordered_map<VoxelKey, Voxel, VoxelKeyHash> voxels_;
};

}  // namespace pv::reference
