// Scene files and the Engine on PoCL: save -> open gives the same painting (leaf voxels, colours,
// surfaces, transforms, settings) in a fresh engine, a smaller one that must grow, and over an
// existing painting; re-saving gives the same bytes; corrupt files leave the open painting as it
// was; the version-1 asset opens; a painted sphere exports as a closed mesh.
//
// PV_WRITE_SCENE_ASSETS=1 rewrites assets/scenes/v1-sample.pvox from the sample painting (do this
// only when adding a new format version's file, never to "fix" the old one).
#include <xxhash.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "polyvox/gpu/surface.h"
#include "polyvox/interchange/mesh_export.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/interchange/scene_io.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"
#include "unit/gltf_validator.h"

namespace pv::interchange {
namespace {

using json = nlohmann::json;

const std::string kAsset = std::string(POLYVOX_SOURCE_DIR) + "/assets/scenes/v1-sample.pvox";

// Two layers (one rotated, one mirrored), add, remove and paint, a box tip: a small painting.
json sample_script() {
    return json::parse(R"({
      "polyvox_replay": 1,
      "commands": [
        {"new_layer": {"name": "Body", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 7}},
        {"new_layer": {"name": "Tilted", "position": [0.2, 0.1, 0.3], "orientation": [0.9239, 0, 0.3827, 0],
                       "voxel_size": 0.005, "depth": 6}},
        {"select": 0},
        {"mirror": {"layer": 0, "point": [64, 0, 0], "normal": [1, 0, 0]}},
        {"brush": {"tool": "add", "size": 0.16, "colour": [0.9, 0.3, 0.1, 1]}},
        {"stroke": {"points": [[0.3, 0.4, 0.5], [0.5, 0.45, 0.55]]}},
        {"brush": {"tool": "remove", "size": 0.08}},
        {"stroke": {"points": [[0.4, 0.45, 0.5], [0.4, 0.45, 0.7]]}},
        {"brush": {"tool": "paint", "size": 0.2, "colour": [0.1, 0.4, 0.9, 1]}},
        {"stroke": {"points": [[0.5, 0.45, 0.55]], "weight": 0.7}},
        {"select": 1},
        {"brush": {"tool": "add", "size": 0.05, "shape": "box", "colour": [0.2, 0.8, 0.3, 1]}},
        {"stroke": {"points": [[0.3, 0.2, 0.4], [0.35, 0.25, 0.45]]}}
      ]})");
}

EngineDesc small_engine(uint32_t capacity) {
    EngineDesc d;
    d.voxel_state.capacity_nodes = capacity;
    return d;
}

void paint(Engine& engine, const json& script) {
    std::ostringstream log;
    const ReplaySummary s = replay(engine, parse_replay(script, "script"), log, false);
    ASSERT_EQ(s.failed, 0u) << log.str();
}

// Everything a scene holds, as the engine sees it: per layer its placement, depth and leaf voxels.
struct Painting {
    struct L {
        Layer layer;
        uint32_t depth;
        std::vector<LeafVoxel> voxels;
    };
    std::vector<L> layers;
    std::optional<LayerId> selected;
    Brush brush;
};

Painting painting(Engine& engine) {
    Painting p;
    const VoxelStateSnapshot s = engine.state().snapshot();
    for (const Layer& l : engine.layers())
        p.layers.push_back({l, engine.state().depth(l.svo),
                            leaf_voxels(s, engine.state().root(l.svo), engine.state().depth(l.svo))});
    p.selected = engine.selected();
    p.brush = engine.brush();
    return p;
}

void expect_same(const Painting& a, const Painting& b) {
    ASSERT_EQ(a.layers.size(), b.layers.size());
    for (size_t i = 0; i < a.layers.size(); ++i) {
        const Layer &x = a.layers[i].layer, &y = b.layers[i].layer;
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.orientation, y.orientation);
        EXPECT_EQ(x.voxel_size, y.voxel_size);
        EXPECT_EQ(x.visible, y.visible);
        EXPECT_EQ(x.mirror.has_value(), y.mirror.has_value());
        if (x.mirror && y.mirror) {
            EXPECT_EQ(x.mirror->normal, y.mirror->normal);
        }
        EXPECT_EQ(a.layers[i].depth, b.layers[i].depth);
        EXPECT_EQ(a.layers[i].voxels.size(), b.layers[i].voxels.size());
        EXPECT_TRUE(a.layers[i].voxels == b.layers[i].voxels)
            << "layer " << i << ": voxels, colours or surfaces differ";
    }
    EXPECT_EQ(a.selected, b.selected);
    EXPECT_EQ(a.brush.tool, b.brush.tool);
    EXPECT_EQ(a.brush.colour, b.brush.colour);
    EXPECT_EQ(a.brush.extent, b.brush.extent);
    EXPECT_EQ(a.brush.shape, b.brush.shape);
}

std::string temp_path(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "polyvox_scene_io_test";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SceneIo, SaveThenOpenGivesTheSamePaintingAndTheSameBytes) {
    Engine engine(test::runtime(), small_engine(1u << 16));
    paint(engine, sample_script());
    const Painting before = painting(engine);
    ASSERT_GT(before.layers[0].voxels.size(), 1000u);
    const std::vector<glm::vec4> palette{{0.9f, 0.3f, 0.1f, 1.0f}, {0.1f, 0.4f, 0.9f, 1.0f}};
    const std::string path = temp_path("round_trip.pvox");
    save_engine_scene(engine, path, palette);

    Engine fresh(test::runtime(), small_engine(1u << 16));
    fresh.state().take_changed_ranges();
    const SceneData opened = open_scene_file(fresh, path);
    EXPECT_EQ(opened.palette, palette);
    // Without a growth, the renderer's copy is told about the trees' nodes only, not the free
    // nodes after them.
    ASSERT_EQ(fresh.state().capacity(), 1u << 16);
    const std::vector<NodeRange> changed = fresh.state().take_changed_ranges();
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0].first, 0u);
    EXPECT_EQ(changed[0].count, capture_scene(fresh).total_nodes());
    expect_same(before, painting(fresh));
    PV_EXPECT_VALID(fresh.state());

    const std::string again = temp_path("round_trip_again.pvox");
    save_engine_scene(fresh, again, palette);
    EXPECT_EQ(read_bytes(path), read_bytes(again))
        << "a scene saved, opened and saved again changed its bytes";

    // The opened painting keeps working: another stroke lands and the state stays valid.
    json more = json::parse(R"({"polyvox_replay": 1, "commands": [
        {"brush": {"tool": "add", "size": 0.06, "colour": [1, 1, 0, 1]}},
        {"stroke": {"layer": 0, "points": [[0.2, 0.2, 0.2], [0.25, 0.2, 0.2]]}}]})");
    paint(fresh, more);
    PV_EXPECT_VALID(fresh.state());
    EXPECT_GT(painting(fresh).layers[0].voxels.size(), before.layers[0].voxels.size());

    if (std::getenv("PV_WRITE_SCENE_ASSETS")) {
        std::filesystem::create_directories(std::filesystem::path(kAsset).parent_path());
        std::filesystem::copy_file(path, kAsset, std::filesystem::copy_options::overwrite_existing);
    }
}

TEST(SceneIo, OpeningGrowsASmallDataBufferAndReplacesAnExistingPainting) {
    Engine big(test::runtime(), small_engine(1u << 16));
    paint(big, sample_script());
    const SceneData scene = capture_scene(big);
    const uint64_t used = scene.total_nodes();

    Engine tiny(test::runtime(), small_engine(256));
    paint(tiny, json::parse(R"({"polyvox_replay": 1, "commands": [
        {"new_layer": {"name": "Old", "voxel_size": 0.01, "depth": 5}},
        {"brush": {"tool": "add", "size": 0.03}}, {"stroke": {"points": [[0.1, 0.1, 0.1]]}}]})"));
    ASSERT_LT(tiny.state().capacity(), used);
    open_scene_into(tiny, scene);
    EXPECT_GE(tiny.state().capacity(), used);
    expect_same(painting(big), painting(tiny));
    PV_EXPECT_VALID(tiny.state());
    EXPECT_EQ(tiny.state().free_nodes(), tiny.state().capacity() - used)
        << "only the scene's nodes are in use";
    // The device's packing and heap initialisation give exactly the host's snapshot (the second
    // layer is shifted past the first, the free lists start after both).
    const VoxelStateSnapshot expected =
        scene_snapshot(scene, tiny.state().capacity(), tiny.state().heap_sets(), tiny.state().max_svos());
    const VoxelStateSnapshot got = tiny.state().snapshot();
    ASSERT_EQ(expected.nodes.size(), got.nodes.size());
    EXPECT_EQ(0, std::memcmp(expected.nodes.data(), got.nodes.data(), got.nodes.size() * sizeof(pv_node)))
        << "the Data Buffer differs from scene_snapshot's";
    EXPECT_EQ(expected.heads, got.heads);
    ASSERT_EQ(expected.heap.size(), got.heap.size());
    EXPECT_EQ(0, std::memcmp(expected.heap.data(), got.heap.data(), got.heap.size() * sizeof(pv_heap_set)))
        << "the Heap Buffer differs from scene_snapshot's";
}

TEST(SceneIo, CorruptFilesLeaveTheOpenPaintingUntouched) {
    Engine engine(test::runtime(), small_engine(1u << 16));
    paint(engine, sample_script());
    const SceneData scene = capture_scene(engine);
    const std::vector<uint8_t> good = encode_scene(scene);
    const Painting before = painting(engine);
    const VoxelStateSnapshot raw_before = engine.state().snapshot();

    std::vector<std::pair<std::string, std::vector<uint8_t>>> corpus;
    corpus.push_back({"truncated", std::vector<uint8_t>(good.begin(), good.begin() + long(good.size() / 2))});
    corpus.push_back({"end section cut off", std::vector<uint8_t>(good.begin(), good.end() - 32)});
    std::vector<uint8_t> flipped = good;
    flipped[good.size() / 3] ^= 0x40;
    corpus.push_back({"flipped byte", flipped});
    std::vector<uint8_t> newer = good;
    newer[8] = 2;
    const uint64_t header_sum = XXH3_64bits(newer.data(), 24);
    std::memcpy(newer.data() + 24, &header_sum, 8);
    corpus.push_back({"newer version", newer});
    std::vector<uint8_t> wrong_sum = good;
    wrong_sum[32 + 24] ^= 0x01;  // the settings section's checksum field
    corpus.push_back({"wrong checksum", wrong_sum});
    const auto broken = [&](const char* label, auto edit) {
        SceneData s = scene;
        edit(s.layers[0].nodes);
        corpus.push_back({label, detail::encode_scene_unchecked(s)});
    };
    broken("child out of range", [](std::vector<pv_node>& n) { n[0].child[0] = uint32_t(n.size()) + 10; });
    broken("cycle", [](std::vector<pv_node>& n) {
        for (pv_node& x : n)
            if (&x != &n[0] && x.meta == PV_META_MIXED) {
                x.child[0] = 0;
                break;
            }
    });
    broken("duplicated node", [](std::vector<pv_node>& n) {
        for (uint32_t& c : n[0].child)
            if (c == PV_NONE) c = 1;
    });
    SceneData too_deep = scene;
    too_deep.layers[1].depth = PV_MAX_DEPTH + 3;
    corpus.push_back({"depth out of range", detail::encode_scene_unchecked(too_deep)});

    for (const auto& [label, bytes] : corpus) {
        const std::string path = temp_path("corrupt.pvox");
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char*>(bytes.data()), long(bytes.size()));
        }
        try {
            open_scene_file(engine, path);
            ADD_FAILURE() << label << ": opened";
        } catch (const SceneFileError& e) {
            EXPECT_NE(std::string(e.what()).find("corrupt.pvox"), std::string::npos)
                << label << ": " << e.what();
            std::printf("%-48s -> %s\n", label.c_str(), e.what());
        }
        const VoxelStateSnapshot raw_after = engine.state().snapshot();
        EXPECT_EQ(0, std::memcmp(raw_before.nodes.data(), raw_after.nodes.data(),
                                 raw_before.nodes.size() * sizeof(pv_node)))
            << label << ": the Data Buffer changed";
        EXPECT_EQ(raw_before.heads, raw_after.heads) << label;
    }
    expect_same(before, painting(engine));
    PV_EXPECT_VALID(engine.state());

    // A scene with more layers than the Head Buffer holds is refused the same way.
    SceneData crowded = scene;
    while (crowded.layers.size() <= engine.state().max_svos()) {
        crowded.layers.push_back(scene.layers[1]);
        crowded.layers.back().layer.id = LayerId{uint32_t(100 + crowded.layers.size())};
    }
    EXPECT_THROW(open_scene_into(engine, crowded), SceneFileError);
    expect_same(before, painting(engine));
}

TEST(SceneIo, TheVersion1AssetOpens) {
    Engine engine(test::runtime(), small_engine(1u << 12));
    const SceneData opened = open_scene_file(engine, kAsset);
    PV_EXPECT_VALID(engine.state());
    const Painting p = painting(engine);
    ASSERT_EQ(p.layers.size(), 2u);
    EXPECT_EQ(p.layers[0].layer.name, "Body");
    EXPECT_EQ(p.layers[1].layer.name, "Tilted");
    EXPECT_EQ(p.layers[0].depth, 7u);
    EXPECT_GT(p.layers[0].voxels.size(), 1000u);
    EXPECT_GT(p.layers[1].voxels.size(), 100u);
    // Saving what was opened gives the asset's bytes: version 1 is still what this build writes.
    if (kSceneFormatVersion == 1) {
        EXPECT_EQ(encode_scene(capture_scene(engine, opened.palette)), read_bytes(kAsset));
    }
}

TEST(SceneIo, APaintedSphereExportsAsAClosedMeshNearTheSphere) {
    Engine engine(test::runtime(), small_engine(1u << 16));
    const glm::vec3 centre(0.33f, 0.31f, 0.32f);
    const float radius = 0.1f, voxel = 0.01f;
    json script = json::parse(R"({"polyvox_replay": 1, "commands": [
        {"new_layer": {"name": "Sphere", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 6}},
        {"brush": {"tool": "add", "size": 0.2, "colour": [0.2, 0.6, 0.9, 1]}},
        {"stroke": {"points": [[0.33, 0.31, 0.32]]}}]})");
    paint(engine, script);
    const std::vector<Mesh> meshes = scene_meshes(capture_scene(engine));
    ASSERT_EQ(meshes.size(), 1u);
    const Mesh& m = meshes[0];
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < m.triangles(); ++t)
        for (int e = 0; e < 3; ++e) {
            uint32_t a = m.indices[3 * t + e], b = m.indices[3 * t + (e + 1) % 3];
            ++edges[{std::min(a, b), std::max(a, b)}];
        }
    size_t bad_edges = 0;
    for (const auto& [edge, count] : edges) bad_edges += count != 2;
    EXPECT_EQ(bad_edges, 0u) << "every edge shared by exactly two triangles";
    float worst = 0.0f;
    for (const glm::vec3& p : m.positions)
        worst = std::max(worst, std::abs(glm::length(p - centre) - radius) / voxel);
    EXPECT_LT(worst, 0.5f) << "vertices within half a voxel of the sphere";
    const uint32_t painted = pv_pack_rgba8(std::array<float, 4>{0.2f, 0.6f, 0.9f, 1.0f}.data());
    for (const glm::vec4& c : m.colours)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(c[k], pv_rgba8_channel(painted, k), 1e-5f);
    std::printf("painted sphere: %zu triangles, worst distance %.3f voxels\n", m.triangles(), worst);
    const std::string glb = temp_path("sphere.glb");
    write_meshes(glb, meshes);
    EXPECT_GT(std::filesystem::file_size(glb), 1000u);
    pv::test::expect_valid_gltf(glb);
}

}  // namespace
}  // namespace pv::interchange
