// MagicaVoxel .vox export (vox_export.h) read back by vox_reader.h, a reader written from the
// published specification alone. Expected voxels, positions, translations and chunk orders are
// counted by hand from the painted voxels and the axis rule (i, j, k) -> (i, -1 - k, j).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <tuple>

#include "polyvox/interchange/vox_export.h"
#include "vox_reader.h"
#include "voxel_scene_builder.h"

namespace pv::test {
namespace {

using interchange::encode_vox;
using interchange::SceneData;
using interchange::VoxExport;

using Position = std::tuple<int64_t, int64_t, int64_t>;

std::map<Position, uint32_t> colours_by_position(const VoxFileData& file) {
    std::map<Position, uint32_t> out;
    for (const PlacedVoxel& v : placed_voxels(file)) {
        EXPECT_TRUE(out.emplace(Position{v.x, v.y, v.z}, file.palette[v.index]).second)
            << "two voxels at " << v.x << " " << v.y << " " << v.z;
    }
    return out;
}

SceneData scene_of(std::vector<interchange::SceneLayer> layers) {
    SceneData s;
    s.layers = std::move(layers);
    return s;
}

const uint32_t kRed = rgb(230, 20, 10), kTeal = rgb(10, 200, 128);

TEST(VoxExport, ABoxOfTwoColoursReadsBackVoxelByVoxel) {
    // 3 x 2 x 1 voxels (i 0..2, j 0..1, k 0): red where i < 2, teal at i = 2.
    std::vector<PaintedVoxel> box;
    for (uint32_t j = 0; j < 2; ++j)
        for (uint32_t i = 0; i < 3; ++i) box.push_back({i, j, 0, i < 2 ? kRed : kTeal});
    const VoxExport out = encode_vox(scene_of({layer_of("Box", box, 3)}), false, "box.vox");
    const VoxFileData file = read_vox(out.bytes);

    EXPECT_EQ(file.version, 150);
    const std::vector<std::string> chunks{"SIZE", "XYZI", "nTRN", "nGRP", "nTRN",
                                          "nGRP", "nTRN", "nSHP", "LAYR", "RGBA"};
    EXPECT_EQ(file.chunk_ids, chunks);
    ASSERT_EQ(file.models.size(), 1u);
    // x spans i (3), y spans k (1), z spans j (2): z is up in MagicaVoxel.
    EXPECT_EQ(file.models[0].size_x, 3);
    EXPECT_EQ(file.models[0].size_y, 1);
    EXPECT_EQ(file.models[0].size_z, 2);
    EXPECT_EQ(file.models[0].voxels.size(), 6u);

    // The palette holds the painted sRGB bytes exactly, opaque.
    const uint32_t red = 230 | 20 << 8 | 10 << 16 | 0xFFu << 24,
                   teal = 10 | 200 << 8 | 128 << 16 | 0xFFu << 24;
    const std::map<Position, uint32_t> expected{{{0, -1, 0}, red}, {{1, -1, 0}, red}, {{2, -1, 0}, teal},
                                                {{0, -1, 1}, red}, {{1, -1, 1}, red}, {{2, -1, 1}, teal}};
    EXPECT_EQ(colours_by_position(file), expected);

    for (const PlacedVoxel& v : placed_voxels(file)) {
        EXPECT_EQ(v.name, "Box");
        EXPECT_EQ(v.layer, 0);
    }
    ASSERT_EQ(file.layers.size(), 1u);
    EXPECT_EQ(file.layers[0].id, 0);
    EXPECT_EQ(file.layers[0].attributes.at("_name"), "Box");
    EXPECT_EQ(file.layers[0].attributes.at("_hidden"), "0");
    EXPECT_EQ(file.layers[0].reserved, -1);
    EXPECT_EQ(file.transforms.at(0).child, 1);  // the root transform holds the root group
    EXPECT_EQ(file.transforms.at(0).reserved, -1);
    EXPECT_EQ(file.transforms.at(0).frames, 1);

    ASSERT_EQ(out.layers.size(), 1u);
    EXPECT_EQ(out.layers[0].voxels, 6u);
    EXPECT_EQ(out.layers[0].models, 1u);
    EXPECT_EQ(out.layers[0].level, 3u);
    EXPECT_FALSE(out.layers[0].coarsened);
    EXPECT_DOUBLE_EQ(out.layers[0].voxel_metres, 0.01f);
    EXPECT_EQ(out.distinct_colours, 2u);
    EXPECT_EQ(out.palette_colours, 2u);
    EXPECT_EQ(out.largest_colour_error, 0u);
}

TEST(VoxExport, ALayerWiderThanAModelIsCutInto256VoxelTiles) {
    // 300 voxels along i: models of 256 and 44 voxels, each placed by its own transform.
    std::vector<PaintedVoxel> row;
    for (uint32_t i = 0; i < 300; ++i) row.push_back({i, 0, 0, kTeal});
    const VoxExport out = encode_vox(scene_of({layer_of("Row", row, 9)}), false, "row.vox");
    const VoxFileData file = read_vox(out.bytes);

    const std::vector<std::string> chunks{"SIZE", "XYZI", "SIZE", "XYZI", "nTRN", "nGRP", "nTRN",
                                          "nGRP", "nTRN", "nSHP", "nTRN", "nSHP", "LAYR", "RGBA"};
    EXPECT_EQ(file.chunk_ids, chunks);
    ASSERT_EQ(file.models.size(), 2u);
    EXPECT_EQ(std::make_tuple(file.models[0].size_x, file.models[0].size_y, file.models[0].size_z),
              std::make_tuple(256, 1, 1));
    EXPECT_EQ(std::make_tuple(file.models[1].size_x, file.models[1].size_y, file.models[1].size_z),
              std::make_tuple(44, 1, 1));
    // The layer's transform (node 2) is named; its group (3) holds one transform per model (4, 6),
    // translated to the model's centre: 0 + 256 / 2 and 256 + 44 / 2 along x, -1 + 1 / 2 along y.
    EXPECT_EQ(file.transforms.at(2).attributes.at("_name"), "Row");
    EXPECT_EQ(file.groups.at(3).children, (std::vector<int32_t>{4, 6}));
    EXPECT_EQ(file.transforms.at(4).frame.at("_t"), "128 -1 0");
    EXPECT_EQ(file.transforms.at(6).frame.at("_t"), "278 -1 0");
    EXPECT_EQ(file.shapes.at(5).models, (std::vector<int32_t>{0}));
    EXPECT_EQ(file.shapes.at(7).models, (std::vector<int32_t>{1}));

    std::map<Position, uint32_t> expected;
    for (int64_t x = 0; x < 300; ++x) expected[{x, -1, 0}] = 10 | 200 << 8 | 128 << 16 | 0xFFu << 24;
    EXPECT_EQ(colours_by_position(file), expected);
    EXPECT_EQ(out.layers[0].models, 2u);
}

TEST(VoxExport, SolidBlocksBecomeVoxelsAndLayersKeepTheirPlaces) {
    // A 2 x 2 x 2 block of one colour (one SOLID node) and a voxel at (3, 3, 3), at depth 3; the
    // layer 5, 2 and -3 voxels of 1 cm from the origin along x, y and z.
    std::vector<PaintedVoxel> voxels;
    for (uint32_t k = 0; k < 2; ++k)
        for (uint32_t j = 0; j < 2; ++j)
            for (uint32_t i = 0; i < 2; ++i) voxels.push_back({i, j, k, kRed});
    voxels.push_back({3, 3, 3, kTeal});
    interchange::SceneLayer layer = layer_of("Block", voxels, 3, 0.01f, glm::vec3(0.05f, 0.02f, -0.03f));
    ASSERT_EQ(layer.nodes[2].meta, PV_META_SOLID);  // root, its octant 0, then the block
    const VoxFileData file = read_vox(encode_vox(scene_of({layer}), false, "block.vox").bytes);

    // .vox x = 5 + i, y = 3 - 1 - k, z = 2 + j.
    const uint32_t red = 230 | 20 << 8 | 10 << 16 | 0xFFu << 24,
                   teal = 10 | 200 << 8 | 128 << 16 | 0xFFu << 24;
    std::map<Position, uint32_t> expected;
    for (int64_t k = 0; k < 2; ++k)
        for (int64_t j = 0; j < 2; ++j)
            for (int64_t i = 0; i < 2; ++i) expected[{5 + i, 2 - k, 2 + j}] = red;
    expected[{8, -1, 5}] = teal;
    EXPECT_EQ(colours_by_position(file), expected);
}

TEST(VoxExport, HiddenLayersOnlyWhenAskedAndMarkedHidden) {
    interchange::SceneLayer shown = layer_of("Shown", {{0, 0, 0, kRed}}, 2);
    interchange::SceneLayer hidden = layer_of("Hidden", {{1, 0, 0, kTeal}}, 2);
    hidden.layer.visible = false;
    const SceneData scene = scene_of({shown, hidden});

    const VoxFileData visible = read_vox(encode_vox(scene, false, "v.vox").bytes);
    ASSERT_EQ(visible.layers.size(), 1u);
    EXPECT_EQ(placed_voxels(visible).size(), 1u);

    const VoxFileData all = read_vox(encode_vox(scene, true, "a.vox").bytes);
    ASSERT_EQ(all.layers.size(), 2u);
    EXPECT_EQ(all.layers[1].attributes.at("_name"), "Hidden");
    EXPECT_EQ(all.layers[1].attributes.at("_hidden"), "1");
    std::set<std::string> names;
    for (const PlacedVoxel& v : placed_voxels(all)) names.insert(v.name + "/" + std::to_string(v.layer));
    EXPECT_EQ(names, (std::set<std::string>{"Shown/0", "Hidden/1"}));

    // Only a hidden layer has voxels: refused, and the message says how to include it.
    try {
        encode_vox(scene_of({hidden}), false, "h.vox");
        FAIL() << "a scene with nothing visible was exported";
    } catch (const interchange::VoxExportError& e) {
        EXPECT_NE(std::string(e.what()).find("h.vox: nothing to export"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--hidden"), std::string::npos) << e.what();
    }
}

TEST(VoxExport, MoreThan255ColoursAreQuantisedAndTheErrorReported) {
    // 300 distinct colours: red 0..149 with green 0, then red 0..149 with green 100.
    std::vector<PaintedVoxel> row;
    for (uint32_t i = 0; i < 300; ++i) row.push_back({i, 0, 0, rgb(i % 150, (i / 150) * 100, 7)});
    const VoxExport out = encode_vox(scene_of({layer_of("Ramp", row, 9)}), false, "ramp.vox");
    const VoxFileData file = read_vox(out.bytes);
    EXPECT_EQ(out.distinct_colours, 300u);
    EXPECT_EQ(out.palette_colours, 255u);

    std::set<uint8_t> used;
    uint32_t largest = 0;
    for (const PlacedVoxel& v : placed_voxels(file)) {
        used.insert(v.index);
        const uint32_t painted = row[size_t(v.x)].rgba, written = file.palette[v.index];
        for (int c = 0; c < 3; ++c)
            largest = std::max(largest, uint32_t(std::abs(int((painted >> (8 * c)) & 0xFF) -
                                                          int((written >> (8 * c)) & 0xFF))));
    }
    EXPECT_EQ(used.size(), 255u);
    EXPECT_EQ(used.count(0), 0u);  // index 0 is empty space
    EXPECT_EQ(out.largest_colour_error, largest);
    // 300 colours in 255 entries: some neighbours (one apart in red) must share an entry.
    EXPECT_GE(largest, 1u);
    EXPECT_LE(largest, 2u);
}

TEST(VoxExport, ALayerWiderThan2048VoxelsIsWrittenCoarser) {
    // Depth 12: voxels 4095 apart. At level 11 (voxels of 2 cm) they are 2047 apart and fit.
    const VoxExport out =
        encode_vox(scene_of({layer_of("Wide", {{0, 0, 0, kRed}, {4095, 0, 0, kRed}}, 12)}), false, "w.vox");
    ASSERT_EQ(out.layers.size(), 1u);
    EXPECT_TRUE(out.layers[0].coarsened);
    EXPECT_EQ(out.layers[0].level, 11u);
    EXPECT_DOUBLE_EQ(out.layers[0].voxel_metres, double(0.01f) * 2.0);
    const VoxFileData file = read_vox(out.bytes);
    std::set<Position> positions;
    for (const PlacedVoxel& v : placed_voxels(file)) positions.insert({v.x, v.y, v.z});
    EXPECT_EQ(positions, (std::set<Position>{{0, -1, 0}, {2047, -1, 0}}));
    EXPECT_EQ(file.models.size(), 2u);  // tiles 0 and 7 along x
}

// A cube of side 2^depth, SOLID but for its corner voxel (0, 0, 0): 8^depth - 1 voxels in
// 7 * depth + depth nodes.
interchange::SceneLayer cube_but_a_corner(const std::string& name, uint32_t depth) {
    interchange::SceneLayer l;
    l.layer.name = name;
    l.depth = depth;
    for (uint32_t level = 0; level < depth; ++level) {
        const auto parent = uint32_t(l.nodes.size());
        l.nodes.push_back(make_node(PV_META_MIXED, kRed));
        if (level > 0) l.nodes[parent - 8].child[0] = parent;  // the previous MIXED node's octant 0
        for (uint32_t c = 1; c < 8; ++c) {
            l.nodes[parent].child[c] = uint32_t(l.nodes.size());
            l.nodes.push_back(make_node(PV_META_SOLID, kRed));
        }
    }
    return l;
}

TEST(VoxExport, AFileOfTooManyVoxelsIsRefusedNamingTheLayer) {
    // Each cube holds 2^24 - 1 voxels at full detail, within a layer's limit; three pass 2^25.
    const SceneData scene =
        scene_of({cube_but_a_corner("A", 8), cube_but_a_corner("B", 8), cube_but_a_corner("C", 8)});
    try {
        encode_vox(scene, false, "big.vox");
        FAIL() << "50 million voxels were written";
    } catch (const interchange::VoxExportError& e) {
        EXPECT_NE(std::string(e.what()).find("big.vox: layer \"C\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("33554432"), std::string::npos) << e.what();
    }
}

TEST(VoxExport, ASolidRootAtDepth20IsEightVoxels) {
    // 2^60 leaf voxels; its detail is level 1: eight voxels of 2^19 leaves.
    interchange::SceneLayer l;
    l.layer.name = "Huge";
    l.layer.voxel_size = 0.001f;
    l.depth = 20;
    l.nodes = {make_node(PV_META_SOLID, kTeal)};
    const VoxExport out = encode_vox(scene_of({l}), false, "huge.vox");
    ASSERT_EQ(out.layers.size(), 1u);
    EXPECT_EQ(out.layers[0].level, 1u);
    EXPECT_EQ(out.layers[0].voxels, 8u);
    EXPECT_FALSE(out.layers[0].coarsened);
    EXPECT_EQ(placed_voxels(read_vox(out.bytes)).size(), 8u);
}

TEST(VoxExport, WriteVoxWritesTheFileAndARefusalLeavesTheOldOne) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "polyvox_vox_export_test.vox";
    const SceneData scene = scene_of({layer_of("One", {{1, 1, 1, kRed}}, 2)});
    interchange::write_vox(path.string(), scene, false);
    std::ifstream in(path, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    EXPECT_EQ(bytes, encode_vox(scene, false, path.string()).bytes);
    EXPECT_EQ(placed_voxels(read_vox(bytes)).size(), 1u);

    SceneData empty = scene_of({layer_of("Nothing", {}, 2)});
    EXPECT_THROW(interchange::write_vox(path.string(), empty, false), interchange::VoxExportError);
    EXPECT_EQ(std::filesystem::file_size(path), bytes.size());
    std::filesystem::remove(path);
}

TEST(VoxExport, ExtensionIsRecognisedInAnyCase) {
    EXPECT_TRUE(interchange::is_vox_path("a/b/Model.VOX"));
    EXPECT_TRUE(interchange::is_vox_path("m.vox"));
    EXPECT_FALSE(interchange::is_vox_path("m.vdb"));
    EXPECT_FALSE(interchange::is_vox_path("vox"));
}

}  // namespace
}  // namespace pv::test
