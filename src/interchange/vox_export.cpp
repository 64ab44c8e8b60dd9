// vox_export.cpp — MagicaVoxel .vox files (vox_export.h).
//
// Sections:
//   1. Chunk bytes (little-endian ints, STRING, DICT, chunk headers)
//   2. Layers: the level written, the placement in .vox voxels
//   3. Tiles: a layer's voxels cut into models
//   4. The file
#include "polyvox/interchange/vox_export.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <unordered_map>

#include "layer_blocks.h"
#include "polyvox/core/files.h"
#include "vox_palette.h"

namespace pv::interchange {

// ---- 1. Chunk bytes ------------------------------------------------------------------------

namespace {

class Bytes {
public:
    std::vector<uint8_t>& data() { return data_; }
    size_t size() const { return data_.size(); }
    void u8(uint8_t v) { data_.push_back(v); }
    void i32(int64_t v) {
        const auto u = uint32_t(int32_t(v));
        for (int b = 0; b < 4; ++b) data_.push_back(uint8_t(u >> (8 * b)));
    }
    void id(std::string_view four) { data_.insert(data_.end(), four.begin(), four.end()); }
    void string(std::string_view s) {
        i32(int64_t(s.size()));
        data_.insert(data_.end(), s.begin(), s.end());
    }
    void dict(const std::vector<std::pair<std::string, std::string>>& pairs) {
        i32(int64_t(pairs.size()));
        for (const auto& [key, value] : pairs) string(key), string(value);
    }
    // A chunk without children: its header, then what `content` writes.
    template <class Content>
    void chunk(std::string_view four, Content&& content) {
        id(four);
        const size_t at = size();
        i32(0);  // content bytes, patched below
        i32(0);  // children bytes: none
        content();
        patch(at, size() - at - 8);
    }
    void patch(size_t at, size_t value) {
        for (int b = 0; b < 4; ++b) data_[at + size_t(b)] = uint8_t(uint32_t(value) >> (8 * b));
    }

private:
    std::vector<uint8_t> data_;
};

using Dict = std::vector<std::pair<std::string, std::string>>;

}  // namespace

// ---- 2. Layers -------------------------------------------------------------------------------

namespace {

// One exported layer: the level chosen and where its voxels go in the file's grid.
struct PlannedLayer {
    const SceneLayer* scene_layer = nullptr;
    VoxLayerReport report;
    glm::i64vec3 lo{0}, hi{0};  // the box of its voxels in .vox coordinates, [lo, hi)
    glm::i64vec3 origin{0};     // .vox coordinates of the layer's voxel corner (0, 0, 0)
};

// PolyVox (i, j, k), y up, to .vox (x, y, z), z up: a turn about x, so handedness is kept. Voxel
// [k, k + 1) maps to y in [-k - 1, -k).
glm::i64vec3 vox_from_layer(glm::i64vec3 origin, uint64_t i, uint64_t j, uint64_t k) {
    return origin + glm::i64vec3(int64_t(i), -1 - int64_t(k), int64_t(j));
}

// Positions in the file are 32-bit; a tile's translation adds up to 2^11 to the layer's origin.
constexpr double kMaxOrigin = double(int64_t{1} << 30);

std::string layer_name(const SceneLayer& l) {
    return l.layer.name.empty() ? "layer " + to_string(l.layer.id) : l.layer.name;
}

PlannedLayer plan_layer(const SceneLayer& l, const std::string& file) {
    PlannedLayer p;
    p.scene_layer = &l;
    VoxLayerReport& r = p.report;
    r.name = layer_name(l);
    r.depth = l.depth;
    r.hidden = !l.layer.visible;
    r.rotated = std::abs(std::abs(l.layer.orientation.w) - 1.0f) > 1e-6f;
    const uint32_t detail = finest_detail_level(l.nodes, l.depth);
    // The finest level whose voxels and sides fit; level 1 (at most 8 voxels) always does.
    for (r.level = detail;; --r.level) {
        const std::optional<BlockBox> box = block_bounds(l.nodes, l.depth, r.level);
        if (!box) return p;  // nothing filled
        const glm::u64vec3 side = box->hi - box->lo;
        const bool fits = std::max({side.x, side.y, side.z}) <= kMaxVoxSide &&
                          count_voxels(l.nodes, l.depth, r.level) <= kMaxVoxLayerVoxels;
        if (fits || r.level == 1) {
            r.voxels = count_voxels(l.nodes, l.depth, r.level);
            r.coarsened = r.level < detail;
            r.voxel_metres = double(l.layer.voxel_size) * double(uint64_t{1} << (l.depth - r.level));
            const glm::dvec3 at = glm::dvec3(l.layer.position) / r.voxel_metres;
            const glm::dvec3 vox_at(at.x, -at.z, at.y);
            if (!(glm::all(glm::lessThan(glm::abs(vox_at), glm::dvec3(kMaxOrigin)))))
                throw VoxExportError(file + ": layer \"" + r.name + "\" lies more than 2^30 of its voxels (" +
                                     std::to_string(r.voxel_metres) +
                                     " m) from the origin: .vox positions are 32-bit");
            p.origin = glm::i64vec3(glm::round(vox_at));
            const glm::i64vec3 a = vox_from_layer(p.origin, box->lo.x, box->lo.y, box->lo.z);
            const glm::i64vec3 b = vox_from_layer(p.origin, box->hi.x - 1, box->hi.y - 1, box->hi.z - 1);
            p.lo = glm::min(a, b);
            p.hi = glm::max(a, b) + int64_t{1};
            return p;
        }
    }
}

}  // namespace

// ---- 3. Tiles --------------------------------------------------------------------------------

namespace {

constexpr int64_t kTile = kVoxModelSide;
constexpr int64_t kTilesPerAxis = int64_t(kMaxVoxSide) / kTile;

// One model: its voxels as XYZI words (x, y, z, index bytes) relative to the tile's corner, then,
// once closed, relative to the corner of their own bounds.
struct Tile {
    std::vector<uint32_t> xyzi;
    glm::i64vec3 lo{kTile}, hi{-1};  // bounds of the voxels, inclusive
};

// The layer's voxels, cut into tiles of kTile^3 from the corner of the layer's box; empty tiles
// are left out. Calls model(size, translation, xyzi) for each, in tile order.
template <class Model>
void write_tiles(const PlannedLayer& p, const VoxPalette& palette, Model&& model) {
    const SceneLayer& l = *p.scene_layer;
    std::vector<Tile> tiles(size_t(kTilesPerAxis * kTilesPerAxis * kTilesPerAxis));
    for_each_block(l.nodes, l.depth, p.report.level, [&](const VoxelBlock& b) {
        const uint32_t index = palette.index.at(b.rgba & 0xFFFFFFu);
        for (uint64_t dk = 0; dk < b.side; ++dk)
            for (uint64_t dj = 0; dj < b.side; ++dj)
                for (uint64_t di = 0; di < b.side; ++di) {
                    const glm::i64vec3 v =
                        vox_from_layer(p.origin, b.origin.x + di, b.origin.y + dj, b.origin.z + dk) - p.lo;
                    const glm::i64vec3 t = v / kTile, in = v % kTile;
                    Tile& tile = tiles[size_t(t.x + kTilesPerAxis * (t.y + kTilesPerAxis * t.z))];
                    tile.xyzi.push_back(uint32_t(in.x) | uint32_t(in.y) << 8 | uint32_t(in.z) << 16 |
                                        index << 24);
                    tile.lo = glm::min(tile.lo, in);
                    tile.hi = glm::max(tile.hi, in);
                }
    });
    for (int64_t z = 0; z < kTilesPerAxis; ++z)
        for (int64_t y = 0; y < kTilesPerAxis; ++y)
            for (int64_t x = 0; x < kTilesPerAxis; ++x) {
                Tile& tile = tiles[size_t(x + kTilesPerAxis * (y + kTilesPerAxis * z))];
                if (tile.xyzi.empty()) continue;
                const uint32_t shift =
                    uint32_t(tile.lo.x) | uint32_t(tile.lo.y) << 8 | uint32_t(tile.lo.z) << 16;
                for (uint32_t& w : tile.xyzi) w -= shift;  // no borrows: each byte is at least its lo
                const glm::i64vec3 size = tile.hi - tile.lo + int64_t{1};
                const glm::i64vec3 corner = p.lo + glm::i64vec3(x, y, z) * kTile + tile.lo;
                // The spec anchors a model's translation at its centre: voxel v of a model of size s
                // lies at translation + v - floor(s / 2).
                model(size, corner + size / int64_t{2}, tile.xyzi);
                std::vector<uint32_t>().swap(tile.xyzi);  // free as we go: memory follows one layer
            }
}

}  // namespace

// ---- 4. The file -----------------------------------------------------------------------------

bool is_vox_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".vox";
}

VoxExport encode_vox(const SceneData& scene, bool include_hidden, const std::string& name) {
    // Plan every layer first: the limits are checked before a voxel is listed.
    std::vector<PlannedLayer> planned;
    uint64_t total = 0;
    size_t hidden_with_voxels = 0;
    for (const SceneLayer& l : scene.layers) {
        if (!l.layer.visible && !include_hidden) {
            hidden_with_voxels += block_bounds(l.nodes, l.depth, 1).has_value();
            continue;
        }
        PlannedLayer p = plan_layer(l, name);
        if (p.report.voxels == 0) continue;
        total += p.report.voxels;
        if (total > kMaxVoxFileVoxels)
            throw VoxExportError(name + ": layer \"" + p.report.name + "\" brings the file to " +
                                 std::to_string(total) + " voxels; a .vox export holds at most " +
                                 std::to_string(kMaxVoxFileVoxels) + " (hide some layers)");
        planned.push_back(std::move(p));
    }
    if (planned.empty()) throw VoxExportError(nothing_to_export(name, include_hidden, hidden_with_voxels));

    VoxExport out;
    std::unordered_map<uint32_t, uint64_t> voxels_of_colour;
    for (const PlannedLayer& p : planned)
        for_each_block(p.scene_layer->nodes, p.scene_layer->depth, p.report.level, [&](const VoxelBlock& b) {
            voxels_of_colour[b.rgba & 0xFFFFFFu] += b.side * b.side * b.side;
        });
    const VoxPalette palette = build_vox_palette(voxels_of_colour);
    out.distinct_colours = uint32_t(voxels_of_colour.size());
    out.palette_colours = uint32_t(palette.colours.size());
    out.largest_colour_error = palette.largest_error;
    voxels_of_colour = {};

    Bytes f;
    f.id("VOX ");
    f.i32(150);
    f.id("MAIN");
    f.i32(0);
    const size_t children_at = f.size();
    f.i32(0);  // MAIN's children bytes, patched at the end

    // Models first (their ids are their order), remembering where the scene graph puts them.
    struct Placed {
        size_t layer;
        glm::i64vec3 translation;
    };
    std::vector<Placed> models;
    for (size_t li = 0; li < planned.size(); ++li) {
        write_tiles(planned[li], palette,
                    [&](glm::i64vec3 size, glm::i64vec3 translation, const std::vector<uint32_t>& xyzi) {
                        f.chunk("SIZE", [&] { f.i32(size.x), f.i32(size.y), f.i32(size.z); });
                        f.chunk("XYZI", [&] {
                            f.i32(int64_t(xyzi.size()));
                            for (uint32_t w : xyzi) f.i32(int64_t(w));
                        });
                        models.push_back({li, translation});
                        ++planned[li].report.models;
                    });
    }

    // The scene graph: root transform -> root group -> per layer a named transform -> group -> per
    // model a transform (the translation) -> shape. Node ids are given in the order written.
    const auto transform = [&](int node, const Dict& attributes, int child, int layer, const Dict& frame) {
        f.chunk("nTRN", [&] {
            f.i32(node);
            f.dict(attributes);
            f.i32(child);
            f.i32(-1);  // reserved
            f.i32(layer);
            f.i32(1);  // frames
            f.dict(frame);
        });
    };
    const auto group = [&](int node, const std::vector<int>& children) {
        f.chunk("nGRP", [&] {
            f.i32(node);
            f.dict({});
            f.i32(int64_t(children.size()));
            for (int c : children) f.i32(c);
        });
    };
    int next = 2;
    std::vector<int> layer_nodes;
    for (size_t li = 0; li < planned.size(); ++li) {
        layer_nodes.push_back(next);
        next += 2 + 2 * int(planned[li].report.models);
    }
    transform(0, {}, 1, -1, {});
    group(1, layer_nodes);
    size_t model = 0;
    for (size_t li = 0; li < planned.size(); ++li) {
        const VoxLayerReport& r = planned[li].report;
        int node = layer_nodes[li];
        Dict attributes{{"_name", r.name}};
        if (r.hidden) attributes.push_back({"_hidden", "1"});
        transform(node, attributes, node + 1, int(li), {});
        std::vector<int> tiles;
        for (uint32_t m = 0; m < r.models; ++m) tiles.push_back(node + 2 + 2 * int(m));
        group(node + 1, tiles);
        for (int t : tiles) {
            const glm::i64vec3 at = models[model].translation;
            transform(
                t, {}, t + 1, int(li),
                {{"_t", std::to_string(at.x) + " " + std::to_string(at.y) + " " + std::to_string(at.z)}});
            f.chunk("nSHP", [&] {
                f.i32(t + 1);
                f.dict({});
                f.i32(1);  // models
                f.i32(int64_t(model));
                f.dict({});
            });
            ++model;
        }
    }
    for (size_t li = 0; li < planned.size(); ++li)
        f.chunk("LAYR", [&] {
            f.i32(int64_t(li));
            f.dict({{"_name", planned[li].report.name}, {"_hidden", planned[li].report.hidden ? "1" : "0"}});
            f.i32(-1);  // reserved
        });
    // Chunk entry e is palette index e + 1; the 256th entry is never used.
    f.chunk("RGBA", [&] {
        for (size_t e = 0; e < 256; ++e) {
            const uint32_t rgb = e < palette.colours.size() ? palette.colours[e] : 0;
            f.u8(uint8_t(rgb)), f.u8(uint8_t(rgb >> 8)), f.u8(uint8_t(rgb >> 16)), f.u8(255);
        }
    });
    f.patch(children_at, f.size() - children_at - 4);

    for (PlannedLayer& p : planned) out.layers.push_back(p.report);
    for (const VoxLayerReport& r : out.layers)
        out.mixed_voxel_sizes |= std::abs(r.voxel_metres - out.layers.front().voxel_metres) >
                                 1e-6 * out.layers.front().voxel_metres;
    out.bytes = std::move(f.data());
    return out;
}

VoxExport write_vox(const std::string& path, const SceneData& scene, bool include_hidden) {
    VoxExport out = encode_vox(scene, include_hidden, path);
    write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(out.bytes.data()), out.bytes.size()));
    out.bytes = {};
    return out;
}

}  // namespace pv::interchange
