// vdb_export.cpp — OpenVDB .vdb files (vdb_export.h). The only file that includes OpenVDB: its
// headers are heavy to compile. Without POLYVOX_HAVE_OPENVDB, .vdb is refused.
//
// Sections:
//   1. Layers: the memory estimate and the level written
//   2. Grids and the file (OpenVDB)
#include "polyvox/interchange/vdb_export.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <unordered_set>

#include "layer_blocks.h"

#ifdef POLYVOX_HAVE_OPENVDB
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include <glm/gtc/quaternion.hpp>

#include <sstream>

#include "polyvox/core/files.h"
#include "polyvox/core/srgb.h"
#endif

namespace pv::interchange {

// ---- 1. Layers -------------------------------------------------------------------------------

namespace {

// OpenVDB 10's default tree (a root, internal nodes of 32^3 and 16^3 children, leaves of 8^3):
// log2 of the side of each node in voxels, and the bytes of a float node plus a Vec3s node
// (sizeof, plus a leaf's value buffer, which lives on the heap; measured with OpenVDB 10.0).
constexpr uint32_t kLeafLog2 = 3, kLower = 7, kUpper = 12;
constexpr uint64_t kLeafPairBytes = 96 + 512 * 4 + 96 + 512 * 12;
constexpr uint64_t kLowerPairBytes = 33808 + 66576;
constexpr uint64_t kUpperPairBytes = 270352 + 532496;
constexpr uint64_t kRootEntryPairBytes = 2 * 96;  // a std::map entry of each root

uint64_t cell_key(glm::u64vec3 origin, uint32_t log2) {
    const glm::u64vec3 c = origin >> uint64_t(log2);  // coordinates < 2^20
    return c.x | c.y << 21 | c.z << 42;
}

uint64_t saturating_add(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

std::string layer_name(const SceneLayer& l) {
    return l.layer.name.empty() ? "layer " + to_string(l.layer.id) : l.layer.name;
}

}  // namespace

uint64_t estimate_vdb_bytes(const SceneLayer& layer, uint32_t level) {
    // Blocks smaller than a node's side need that node; a block as large is a tile in its parent.
    // Blocks are aligned cubes of a power of two, so each lies in exactly one node of each size.
    std::unordered_set<uint64_t> leaves, lowers, uppers;
    uint64_t root_tiles = 0;
    for_each_block(layer.nodes, layer.depth, level, [&](const VoxelBlock& b) {
        if (b.side < (uint64_t{1} << kLeafLog2)) leaves.insert(cell_key(b.origin, kLeafLog2));
        if (b.side < (uint64_t{1} << kLower)) lowers.insert(cell_key(b.origin, kLower));
        if (b.side < (uint64_t{1} << kUpper)) {
            uppers.insert(cell_key(b.origin, kUpper));
        } else {
            const uint64_t n = b.side >> kUpper;  // side <= 2^20: n^3 <= 2^24
            root_tiles = saturating_add(root_tiles, n * n * n);
        }
    });
    uint64_t bytes = 0;
    bytes = saturating_add(bytes, leaves.size() * kLeafPairBytes);
    bytes = saturating_add(bytes, lowers.size() * kLowerPairBytes);
    bytes = saturating_add(bytes, uppers.size() * kUpperPairBytes);
    bytes = saturating_add(bytes, (uppers.size() + root_tiles) * kRootEntryPairBytes);
    return bytes;
}

bool is_vdb_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".vdb";
}

namespace {

struct PlannedLayer {
    const SceneLayer* scene_layer = nullptr;
    VdbLayerReport report;
};

// The finest level at or above the layer's detail whose estimate fits; level 1 always does (at
// most 8 blocks). Empty layers get voxels = 0.
PlannedLayer plan_layer(const SceneLayer& l) {
    PlannedLayer p;
    p.scene_layer = &l;
    VdbLayerReport& r = p.report;
    r.name = layer_name(l);
    r.depth = l.depth;
    const uint32_t detail = finest_detail_level(l.nodes, l.depth);
    for (r.level = detail; r.level > 1; --r.level)
        if (estimate_vdb_bytes(l, r.level) <= kMaxVdbLayerBytes) break;
    r.coarsened = r.level < detail;
    r.estimated_bytes = estimate_vdb_bytes(l, r.level);
    r.voxels = count_voxels(l.nodes, l.depth, r.level);
    r.voxel_metres = double(l.layer.voxel_size) * double(uint64_t{1} << (l.depth - r.level));
    return p;
}

[[maybe_unused]] std::vector<PlannedLayer> plan(const SceneData& scene, bool include_hidden,
                                                const std::string& path) {
    std::vector<PlannedLayer> planned;
    std::set<std::string> names;
    uint64_t total = 0;
    size_t hidden_with_voxels = 0;
    for (const SceneLayer& l : scene.layers) {
        if (!l.layer.visible && !include_hidden) {
            hidden_with_voxels += block_bounds(l.nodes, l.depth, 1).has_value();
            continue;
        }
        PlannedLayer p = plan_layer(l);
        if (p.report.voxels == 0) continue;
        total = saturating_add(total, p.report.estimated_bytes);
        if (total > kMaxVdbFileBytes)
            throw VdbExportError(path + ": layer \"" + p.report.name + "\" brings the grids to about " +
                                 std::to_string(total >> 20) + " MiB; a .vdb export makes at most " +
                                 std::to_string(kMaxVdbFileBytes >> 20) + " MiB (hide some layers)");
        // Grid names must tell layers apart: a repeated layer name gets the layer's id.
        std::string base = p.report.name;
        if (!names.insert(base).second) names.insert(base += " (layer " + to_string(l.layer.id) + ")");
        p.report.density_grid = base + ".density";
        p.report.colour_grid = base + ".Cd";
        planned.push_back(std::move(p));
    }
    if (planned.empty()) throw VdbExportError(nothing_to_export(path, include_hidden, hidden_with_voxels));
    return planned;
}

}  // namespace

// ---- 2. Grids and the file -------------------------------------------------------------------

#ifndef POLYVOX_HAVE_OPENVDB

bool vdb_export_available() { return false; }

void require_vdb_export(const std::string& path) {
    throw VdbExportError(path +
                         ": this build of PolyVox has no OpenVDB, so it cannot write .vdb (install "
                         "libopenvdb-dev and libboost-dev, e.g. with scripts/setup, and configure again)");
}

VdbExport write_vdb(const std::string& path, const SceneData&, bool) {
    require_vdb_export(path);
    return {};
}

#else

bool vdb_export_available() { return true; }

void require_vdb_export(const std::string&) {}

namespace {

// Index space to world: p_world = position + orientation * (cell * (index + ½)) (layer.h), so an
// OpenVDB voxel, centred on its index, covers the PolyVox voxel exactly. OpenVDB multiplies row
// vectors: row r is where index axis r goes, row 3 the translation.
openvdb::math::Transform::Ptr layer_transform(const Layer& layer, double cell) {
    const glm::dmat3 rotation = glm::mat3_cast(glm::dquat(layer.orientation));
    const glm::dvec3 centre_of_first = glm::dvec3(layer.position) + rotation * glm::dvec3(0.5 * cell);
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = cell * rotation[r][c];  // glm: rotation[r] is column r
    for (int c = 0; c < 3; ++c) m(3, c) = centre_of_first[c];
    return openvdb::math::Transform::createLinearTransform(m);
}

openvdb::Vec3s linear_colour(uint32_t rgba) {
    const auto channel = [&](int c) { return srgb_to_linear(float((rgba >> (8 * c)) & 0xFFu) / 255.0f); };
    return openvdb::Vec3s(channel(0), channel(1), channel(2));
}

}  // namespace

VdbExport write_vdb(const std::string& path, const SceneData& scene, bool include_hidden) {
    const std::vector<PlannedLayer> planned = plan(scene, include_hidden, path);
    openvdb::initialize();  // registers the grid types; safe to call again
    VdbExport out;
    openvdb::GridPtrVec grids;
    try {
        for (const PlannedLayer& p : planned) {
            const SceneLayer& l = *p.scene_layer;
            const openvdb::math::Transform::Ptr transform = layer_transform(l.layer, p.report.voxel_metres);
            openvdb::FloatGrid::Ptr density = openvdb::FloatGrid::create(0.0f);
            openvdb::Vec3SGrid::Ptr colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
            density->setName(p.report.density_grid);
            density->setGridClass(openvdb::GRID_FOG_VOLUME);
            density->setTransform(transform);
            colour->setName(p.report.colour_grid);
            colour->setVectorType(openvdb::VEC_INVARIANT);  // a colour does not turn with the grid
            colour->setTransform(transform->copy());
            auto d = density->getAccessor();
            auto c = colour->getAccessor();
            for_each_block(l.nodes, l.depth, p.report.level, [&](const VoxelBlock& b) {
                const openvdb::Coord lo(int(b.origin.x), int(b.origin.y), int(b.origin.z));
                const openvdb::Vec3s rgb = linear_colour(b.rgba);
                if (b.side == 1) {
                    d.setValueOn(lo, 1.0f);
                    c.setValueOn(lo, rgb);
                } else {
                    // Whole nodes inside the box become tiles: no voxels are listed.
                    const openvdb::CoordBBox box(lo, lo.offsetBy(int(b.side) - 1));
                    density->sparseFill(box, 1.0f, true);
                    colour->sparseFill(box, rgb, true);
                }
            });
            grids.push_back(density);
            grids.push_back(colour);
            out.layers.push_back(p.report);
        }
        std::ostringstream bytes(std::ios::binary);
        openvdb::io::Stream(bytes).write(grids);
        grids.clear();  // the grids' memory goes before the file is written
        out.file_bytes = bytes.view().size();
        write_file_atomically(path, bytes.view());
    } catch (const openvdb::Exception& e) {
        throw VdbExportError(path + ": OpenVDB: " + e.what());
    }
    return out;
}

#endif

}  // namespace pv::interchange
