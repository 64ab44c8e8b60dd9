// The .pvox format on the host: round trips, identical re-saves, compaction, atomic saves, the
// version-1 asset, and a corpus of corrupt files that must each give a clear SceneFileError.
#include <gtest/gtest.h>

#include <xxhash.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "polyvox/gpu/stroke.h"
#include "polyvox/interchange/scene_file.h"
#include "polyvox/voxel_state/leaf_voxels.h"

namespace pv::interchange {
namespace {

using Bytes = std::vector<uint8_t>;

pv_node node(uint8_t meta, uint32_t rgba) {
    pv_node n{};
    n.meta = meta;
    n.attr[PV_ATTR_COLOUR] = rgba;
    n.attr[PV_ATTR_COVERAGE] = meta == PV_META_SOLID ? PV_COVERAGE_FULL : PV_COVERAGE_FULL / 4;
    for (uint32_t& c : n.child) c = PV_NONE;
    return n;
}

// Two layers. Layer 0 (depth 3), breadth-first: 0 root MIXED -> children 0: node 1 (SOLID),
// 3: node 2 (MIXED), 7: node 3 (SOLID); node 2 -> child 5: node 4 (SOLID, with a surface).
// Layer 1 (depth 2): a root with one SOLID child.
SceneData sample_scene() {
    SceneData s;
    SceneLayer a;
    a.layer.id = LayerId{3};
    a.layer.name = "Body";
    a.layer.position = {0.1f, -0.2f, 0.3f};
    a.layer.orientation = glm::normalize(glm::quat(0.9f, 0.1f, 0.3f, -0.2f));
    a.layer.voxel_size = 0.004f;
    a.layer.mirror = MirrorPlane{{4.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    a.depth = 3;
    a.nodes = {node(PV_META_MIXED, 0xFF336699u), node(PV_META_SOLID, 0xFF0000FFu),
               node(PV_META_MIXED, 0xFF00FF00u), node(PV_META_SOLID, 0xFFFF0000u),
               node(PV_META_SOLID, 0x80FFFFFFu)};
    a.nodes[0].child[0] = 1;
    a.nodes[0].child[3] = 2;
    a.nodes[0].child[7] = 3;
    a.nodes[2].child[5] = 4;
    a.nodes[4].surface[0] = 200;
    a.nodes[4].surface[1] = 40;
    a.nodes[4].surface[2] = 17;
    a.nodes[3].attr[PV_ATTR_TOOL] = 42;
    SceneLayer b;
    b.layer.id = LayerId{7};
    b.layer.name = "Hidden \xc3\xa9";
    b.layer.visible = false;
    b.depth = 2;
    b.nodes = {node(PV_META_MIXED, 0xFF808080u), node(PV_META_SOLID, 0xFF808080u)};
    b.nodes[0].child[6] = 1;
    s.layers = {a, b};
    s.selected = LayerId{7};
    s.brush.tool = "paint";
    s.brush.extent = {0.03f, 0.02f, 0.01f};
    s.brush.shape = PV_TIP_BOX;
    s.brush.colour = {0.2f, 0.4f, 0.6f, 1.0f};
    s.brush.params = {0.5f, 0.0f, 1.0f, 0.0f};
    s.palette = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.1f, 0.2f, 0.3f, 0.5f}};
    return s;
}

void expect_same_scene(const SceneData& a, const SceneData& b) {
    ASSERT_EQ(a.layers.size(), b.layers.size());
    for (size_t i = 0; i < a.layers.size(); ++i) {
        const Layer &x = a.layers[i].layer, &y = b.layers[i].layer;
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.orientation, y.orientation);
        EXPECT_EQ(x.voxel_size, y.voxel_size);
        EXPECT_EQ(x.visible, y.visible);
        ASSERT_EQ(x.mirror.has_value(), y.mirror.has_value());
        if (x.mirror) {
            EXPECT_EQ(x.mirror->point, y.mirror->point);
            EXPECT_EQ(x.mirror->normal, y.mirror->normal);
        }
        EXPECT_EQ(a.layers[i].depth, b.layers[i].depth);
        ASSERT_EQ(a.layers[i].nodes.size(), b.layers[i].nodes.size());
        EXPECT_EQ(0, std::memcmp(a.layers[i].nodes.data(), b.layers[i].nodes.data(),
                                 a.layers[i].nodes.size() * sizeof(pv_node)));
    }
    EXPECT_EQ(a.selected, b.selected);
    EXPECT_EQ(a.brush.tool, b.brush.tool);
    EXPECT_EQ(a.brush.extent, b.brush.extent);
    EXPECT_EQ(a.brush.shape, b.brush.shape);
    EXPECT_EQ(a.brush.colour, b.brush.colour);
    EXPECT_EQ(a.brush.params, b.brush.params);
    EXPECT_EQ(a.palette, b.palette);
}

// Offsets where each section (and the END section) starts, and the file's end.
std::vector<size_t> section_boundaries(const Bytes& b) {
    std::vector<size_t> out{32};
    size_t pos = 32;
    while (pos + 32 <= b.size()) {
        uint64_t stored = 0;
        std::memcpy(&stored, b.data() + pos + 8, 8);
        pos += 32 + stored;
        out.push_back(pos);
    }
    return out;
}

void expect_error(const Bytes& bytes, const std::string& needle, const std::string& label) {
    try {
        decode_scene(bytes, "bad.pvox");
        ADD_FAILURE() << label << ": decoded without an error";
    } catch (const SceneFileError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("bad.pvox: ", 0), 0u) << label << ": " << what;
        EXPECT_NE(what.find(needle), std::string::npos)
            << label << ": \"" << what << "\" does not mention \"" << needle << "\"";
    }
}

// A scene whose first layer's nodes are changed by `edit`, framed with valid checksums.
Bytes with_nodes(void (*edit)(std::vector<pv_node>&)) {
    SceneData s = sample_scene();
    edit(s.layers[0].nodes);
    return detail::encode_scene_unchecked(s);
}

TEST(SceneFile, RoundTripKeepsEverything) {
    const SceneData scene = sample_scene();
    const Bytes bytes = encode_scene(scene);
    const SceneData back = decode_scene(bytes);
    expect_same_scene(scene, back);
    for (size_t i = 0; i < scene.layers.size(); ++i) {
        VoxelStateSnapshot a, b;
        a.nodes = scene.layers[i].nodes;
        b.nodes = back.layers[i].nodes;
        EXPECT_EQ(leaf_voxels(a, 0, scene.layers[i].depth), leaf_voxels(b, 0, back.layers[i].depth));
    }
}

TEST(SceneFile, ReencodingGivesIdenticalBytes) {
    const Bytes first = encode_scene(sample_scene());
    const Bytes second = encode_scene(decode_scene(first));
    EXPECT_EQ(first, second);
}

TEST(SceneFile, EmptySceneRoundTrips) {
    SceneData empty;
    const SceneData back = decode_scene(encode_scene(empty));
    EXPECT_TRUE(back.layers.empty());
    EXPECT_FALSE(back.selected.has_value());
}

TEST(SceneFile, CompactionKeepsOnlyReachableNodesBreadthFirst) {
    // The sample's first tree scattered through a larger buffer with free nodes between.
    const SceneData scene = sample_scene();
    const std::vector<pv_node>& tree = scene.layers[0].nodes;
    VoxelStateSnapshot s;
    s.nodes.resize(tree.size() * 3 + 5);
    for (pv_node& n : s.nodes) {
        n = {};
        n.meta = PV_META_FREE;
        for (uint32_t& c : n.child) c = PV_NONE;
    }
    const auto place = [&](uint32_t i) {
        return uint32_t(s.nodes.size() - 1 - 3 * i);
    };  // reversed, spread out
    for (uint32_t i = 0; i < tree.size(); ++i) {
        pv_node n = tree[i];
        for (uint32_t& c : n.child)
            if (c != PV_NONE) c = place(c);
        s.nodes[place(i)] = n;
    }
    const std::vector<pv_node> compact = compact_svo(s, place(0), scene.layers[0].depth, "layer");
    ASSERT_EQ(compact.size(), tree.size());
    EXPECT_EQ(0, std::memcmp(compact.data(), tree.data(), tree.size() * sizeof(pv_node)));
    // A shared child is refused with a clear message.
    s.nodes[place(0)].child[1] = s.nodes[place(0)].child[0];
    EXPECT_THROW(compact_svo(s, place(0), scene.layers[0].depth, "layer"), SceneFileError);
}

TEST(SceneFile, EncodingRefusesWhatNoReaderWouldAccept) {
    SceneData s = sample_scene();
    s.layers[0].layer.voxel_size = std::nanf("");
    EXPECT_THROW(encode_scene(s), SceneFileError);
    s = sample_scene();
    s.brush.tool = "../../etc/passwd";
    EXPECT_THROW(encode_scene(s), SceneFileError);
    s = sample_scene();
    s.layers[1].layer.id = s.layers[0].layer.id;
    EXPECT_THROW(encode_scene(s), SceneFileError);
}

TEST(SceneFile, TruncatedAtEverySectionBoundaryIsRefused) {
    const Bytes good = encode_scene(sample_scene());
    const std::vector<size_t> ends = section_boundaries(good);
    ASSERT_EQ(ends.back(), good.size());
    ASSERT_EQ(ends.size(),
              4 + sample_scene().layers.size());  // SETT's start, then the end of SETT, LAYR, NODE x n, END
    for (size_t cut : ends) {
        if (cut == good.size()) continue;
        expect_error(Bytes(good.begin(), good.begin() + long(cut)), "truncated",
                     "cut at " + std::to_string(cut));
        if (cut > 40)
            expect_error(Bytes(good.begin(), good.begin() + long(cut - 7)), "truncated", "cut inside");
    }
    expect_error(Bytes(good.begin(), good.begin() + 20), "truncated", "cut in the header");
    expect_error({}, "truncated", "empty file");
}

TEST(SceneFile, EveryFlippedByteIsRefused) {
    const Bytes good = encode_scene(sample_scene());
    for (size_t i = 0; i < good.size(); ++i) {
        Bytes bad = good;
        bad[i] ^= 0x5A;
        EXPECT_THROW(decode_scene(bad, "bad.pvox"), SceneFileError) << "byte " << i;
    }
    Bytes longer = good;
    longer.push_back(0);
    expect_error(longer, "unexpected bytes", "a trailing byte");
}

TEST(SceneFile, WrongMagicChecksumAndVersionAreNamed) {
    const Bytes good = encode_scene(sample_scene());
    Bytes bad = good;
    bad[0] = 'X';
    expect_error(bad, "magic", "magic");
    bad = good;
    bad[24] ^= 1;  // the header's checksum
    expect_error(bad, "checksum", "header checksum");
    bad = good;
    bad[32 + 24] ^= 1;  // the settings section's checksum
    expect_error(bad, "checksum", "section checksum");
    bad = good;
    bad[good.size() - 40] ^= 0x10;  // inside the last NODE section's payload
    expect_error(bad, "checksum", "payload");
    // A newer version with a correct header checksum.
    bad = good;
    const uint32_t v2 = kSceneFormatVersion + 1;
    std::memcpy(bad.data() + 8, &v2, 4);
    const uint64_t sum = XXH3_64bits(bad.data(), 24);
    std::memcpy(bad.data() + 24, &sum, 8);
    expect_error(bad, "newer", "version");
}

TEST(SceneFile, BrokenTreesWithValidChecksumsAreNamed) {
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[0].child[2] = uint32_t(n.size()); }),
                 "out of range", "child");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[2].child[5] = 0; }), "cycle", "cycle");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[0].child[6] = n[0].child[7]; }),
                 "referenced twice", "duplicate");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[1].meta = 7; }), "unknown meta", "meta");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[1].meta = PV_META_FREE; }), "unknown meta",
                 "free node");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n.push_back(n.back()); }), "not referenced",
                 "stray node");
    expect_error(with_nodes([](std::vector<pv_node>& n) { n[1].child[0] = 4; }), "has children",
                 "solid with children");
    SceneData s = sample_scene();
    s.layers[0].depth = PV_MAX_DEPTH + 1;
    expect_error(detail::encode_scene_unchecked(s), "depth", "depth too large");
    s.layers[0].depth = 0;
    expect_error(detail::encode_scene_unchecked(s), "depth", "depth zero");
    s = sample_scene();
    s.layers[0].depth = 1;  // the sample's tree reaches level 2
    expect_error(detail::encode_scene_unchecked(s), "leaf level", "tree deeper than the depth");
    s = sample_scene();
    s.selected = LayerId{999};
    expect_error(detail::encode_scene_unchecked(s), "selected", "selection");
    s = sample_scene();
    s.brush.shape = 9;
    expect_error(detail::encode_scene_unchecked(s), "shape", "shape");
}

TEST(SceneFile, ASharedNodeNamesBothParents) {
    // 0 -> 1, 2; 1 -> 3 and 2 -> 3: the reader names the first parent it met and the second.
    std::vector<pv_node> n(4);
    for (pv_node& x : n) {
        x = {};
        x.meta = PV_META_MIXED;
        for (uint32_t& c : x.child) c = PV_NONE;
    }
    n[3].meta = PV_META_SOLID;
    n[0].child[0] = 1, n[0].child[5] = 2, n[1].child[4] = 3, n[2].child[1] = 3;
    EXPECT_EQ(check_compacted(n, 3), "node 3 is referenced twice (by nodes 1 and 2)");
    n[2].child[1] = PV_NONE;
    n[1].child[7] = 3;  // the same parent twice
    EXPECT_EQ(check_compacted(n, 3), "node 3 is referenced twice (by nodes 1 and 1)");
}

TEST(SceneFile, SaveIsAtomicAndLoadNamesTheFile) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "polyvox_scene_file_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "a.pvox").string();
    save_scene(path, SceneData{});
    save_scene(path, sample_scene());  // over the old one
    expect_same_scene(load_scene(path), sample_scene());
    size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u) << "a temporary file was left behind";
    try {
        load_scene((dir / "missing.pvox").string());
        ADD_FAILURE();
    } catch (const SceneFileError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.pvox"), std::string::npos);
    }
    // A save that cannot be written leaves the old file as it was.
    SceneData bad = sample_scene();
    bad.layers[0].nodes[0].child[0] = 12345;
    EXPECT_THROW(save_scene(path, bad), SceneFileError);
    expect_same_scene(load_scene(path), sample_scene());
    std::filesystem::remove_all(dir);
}

// The committed version-1 file (assets/scenes/v1-sample.pvox, written by scene_io_test with
// PV_WRITE_SCENE_ASSETS=1 from a small replayed painting) still opens.
TEST(SceneFile, TheVersion1AssetOpens) {
    const SceneData s = load_scene(std::string(POLYVOX_SOURCE_DIR) + "/assets/scenes/v1-sample.pvox");
    ASSERT_EQ(s.layers.size(), 2u);
    EXPECT_EQ(s.layers[0].layer.name, "Body");
    EXPECT_EQ(s.layers[1].layer.name, "Tilted");
    EXPECT_TRUE(s.layers[0].layer.mirror.has_value());
    EXPECT_EQ(s.brush.tool, "add");
    uint64_t voxels = 0;
    for (const SceneLayer& l : s.layers) {
        VoxelStateSnapshot snap;
        snap.nodes = l.nodes;
        voxels += leaf_voxels(snap, 0, l.depth).size();
    }
    EXPECT_GT(voxels, 1000u);
}

}  // namespace
}  // namespace pv::interchange
