// The Interchange's engine on PoCL: replayed scripts against the CPU reference (placed in its
// layers by this file's own arithmetic, not by layer_stroke), memory pressure through the flag
// loop, strokes into rotated and scaled layers, mirrors, and bad input. tip_orientation_test.cpp
// checks the tips' turn in the world; tip_ties_test.cpp the voxels on their surfaces.
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "polyvox/yggdrasil/reference_tools.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

using json = nlohmann::json;
using reference::ReferenceVoxel;

// Two layers, several colours, add, remove and paint: a small painting.
json painting_script(uint32_t capacity_nodes) {
    json j = json::parse(R"({
      "polyvox_replay": 1,
      "commands": [
        {"new_layer": {"name": "Body", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 7}},
        {"new_layer": {"name": "Tilted", "position": [0.2, 0.1, 0.3], "orientation": [0.9239, 0, 0.3827, 0],
                       "voxel_size": 0.005, "depth": 7}},
        {"select": 0},
        {"brush": {"tool": "add", "size": 0.16, "colour": [0.9, 0.3, 0.1, 1]}},
        {"stroke": {"points": [[0.3, 0.4, 0.5], [0.5, 0.45, 0.55], [0.8, 0.6, 0.6]]}},
        {"brush": {"tool": "remove", "size": 0.08}},
        {"stroke": {"points": [[0.5, 0.45, 0.5], [0.5, 0.45, 0.7]]}},
        {"brush": {"tool": "paint", "size": 0.2, "colour": [0.1, 0.4, 0.9, 1]}},
        {"stroke": {"points": [[0.75, 0.6, 0.6]], "weight": 0.7}},
        {"select": 1},
        {"brush": {"tool": "add", "size": 0.05, "shape": "box", "colour": [0.2, 0.8, 0.3, 1]}},
        {"stroke": {"points": [[0.3, 0.2, 0.4], [0.4, 0.3, 0.45]]}},
        {"brush": {"extent": [0.09, 0.02, 0.04]}},
        {"stroke": {"points": [[0.35, 0.3, 0.35], [0.38, 0.32, 0.3]], "orientation": [0.9659, 0.2588, 0, 0]}}
      ]})");
    j["memory"]["capacity_nodes"] = capacity_nodes;
    return j;
}

// The reference's own placement arithmetic, written out here so that it shares nothing with
// layer.cpp or layer_stroke.cpp (which the engine uses): quaternions as (w, x, y, z) doubles read
// from glm::quat by name, Hamilton products and rotations by hand.
struct HandQuat {
    double w, x, y, z;
};

HandQuat hand_quat(const glm::quat& q) {
    const double n = std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

HandQuat conjugate(const HandQuat& q) { return {q.w, -q.x, -q.y, -q.z}; }

HandQuat product(const HandQuat& a, const HandQuat& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// v + 2 w (q x v) + 2 q x (q x v)
void rotate(const HandQuat& q, const double v[3], double out[3]) {
    const double c[3] = {q.y * v[2] - q.z * v[1], q.z * v[0] - q.x * v[2], q.x * v[1] - q.y * v[0]};
    const double cc[3] = {q.y * c[2] - q.z * c[1], q.z * c[0] - q.x * c[2], q.x * c[1] - q.y * c[0]};
    for (int k = 0; k < 3; ++k) out[k] = v[k] + 2.0 * q.w * c[k] + 2.0 * cc[k];
}

// A world-space segment in the layer's voxels: p_layer = R^-1 (p_world - position) / voxel_size,
// tip orientation R^-1 q, extents and speed in voxels.
pv_stroke reference_stroke(const CreateLayer& layer, const PaintSegment& p) {
    const HandQuat to_layer = conjugate(hand_quat(layer.orientation));
    pv_stroke s{};
    for (int e = 0; e < 2; ++e) {
        const glm::vec3 world = e == 0 ? p.p0 : p.p1;
        const double d[3] = {double(world.x) - layer.position.x, double(world.y) - layer.position.y,
                             double(world.z) - layer.position.z};
        double local[3];
        rotate(to_layer, d, local);
        float* out = e == 0 ? s.p0 : s.p1;
        for (int k = 0; k < 3; ++k) out[k] = float(local[k] / layer.voxel_size);
    }
    const HandQuat q = product(to_layer, hand_quat(p.orientation));
    s.orientation.x = float(q.x);
    s.orientation.y = float(q.y);
    s.orientation.z = float(q.z);
    s.orientation.w = float(q.w);
    for (int k = 0; k < 3; ++k) s.extent[k] = p.brush.extent[k] / layer.voxel_size;
    for (int k = 0; k < 4; ++k) {
        s.colour[k] = p.brush.colour[k];
        s.params[k] = p.brush.params[k];
    }
    s.weight = p.weight;
    s.speed = p.speed / layer.voxel_size;
    s.phase = p.phase;
    s.shape = p.brush.shape;
    return s;
}

// The same commands on the CPU reference: one ReferenceSvo per layer, each segment placed in its
// layer by reference_stroke above (not by layer_stroke), then painted by the reference tools.
std::vector<std::vector<ReferenceVoxel>> reference_painting(const ReplayScript& script,
                                                            const Engine& engine) {
    std::vector<reference::ReferenceSvo> svos;
    std::vector<CreateLayer> layers;
    for (const Command& c : script.commands) {
        if (const auto* l = std::get_if<CreateLayer>(&c)) {
            svos.emplace_back(l->depth);
            layers.push_back(*l);
        } else if (const auto* p = std::get_if<PaintSegment>(&c)) {
            svos[p->layer.value].apply(p->brush.tool, reference_stroke(layers[p->layer.value], *p));
        }
    }
    EXPECT_EQ(layers.size(), engine.layers().size());
    std::vector<std::vector<ReferenceVoxel>> out;
    for (const auto& svo : svos) out.push_back(svo.sorted_voxels());
    return out;
}

std::vector<std::vector<ReferenceVoxel>> engine_painting(Engine& engine) {
    std::vector<std::vector<ReferenceVoxel>> out;
    const VoxelStateSnapshot snapshot = engine.state().snapshot();
    for (const Layer& l : engine.layers()) {
        std::vector<ReferenceVoxel> voxels;
        for (const LeafVoxel& v :
             leaf_voxels(snapshot, engine.state().root(l.svo), engine.state().depth(l.svo)))
            voxels.push_back({v.i, v.j, v.k, v.rgba});
        out.push_back(voxels);
    }
    return out;
}

TEST(Interchange, AReplayedScriptPaintsWhatTheCpuReferencePaints) {
    const ReplayScript script = parse_replay(painting_script(1u << 19), "painting");
    EXPECT_EQ(script.strokes, 5u);
    Engine engine(test::runtime(), script.engine);
    std::ostringstream log;
    const ReplaySummary summary = replay(engine, script, log, false);
    EXPECT_EQ(summary.failed, 0u) << log.str();
    EXPECT_GT(summary.segments, 4u);
    PV_EXPECT_VALID(engine.state());
    const auto device = engine_painting(engine);
    const auto cpu = reference_painting(script, engine);
    ASSERT_EQ(device.size(), 2u);
    for (size_t l = 0; l < 2; ++l) {
        EXPECT_GT(cpu[l].size(), 100u) << "layer " << l << " should hold a painting";
        EXPECT_EQ(device[l], cpu[l]) << "layer " << l;
    }
}

TEST(Interchange, ATinyFirstBufferGivesTheSamePaintingThroughTheFlagLoop) {
    const ReplayScript ample = parse_replay(painting_script(1u << 19), "ample");
    const ReplayScript tiny = parse_replay(painting_script(2048), "tiny");
    Engine a(test::runtime(), ample.engine), b(test::runtime(), tiny.engine);
    std::ostringstream log;
    replay(a, ample, log, false);
    const ReplaySummary s = replay(b, tiny, log, false);
    EXPECT_EQ(s.failed, 0u) << log.str();
    EXPECT_GT(b.state().capacity(), 2048u) << "the buffer should have grown";
    PV_EXPECT_VALID(b.state());
    EXPECT_EQ(engine_painting(a), engine_painting(b));
}

TEST(Interchange, AStrokeInARotatedScaledLayerLandsWhereTheTipWasInTheWorld) {
    Engine engine(
        test::runtime(),
        {.voxel_state = {.capacity_nodes = 1u << 18}, .memory = {}, .history_bytes = kDefaultHistoryBytes});
    const glm::quat turn = glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(1, 2, 0.5f)));
    ASSERT_TRUE(engine.run(CreateLayer{"turned", {0.4f, -0.2f, 0.1f}, turn, 0.004f, 8}).ok);
    PaintSegment dab;
    dab.layer = LayerId{0};
    dab.brush.extent = glm::vec3(0.05f);
    dab.p0 = dab.p1 = {0.6f, 0.2f, 0.5f};
    ASSERT_TRUE(engine.run(dab).ok);
    const Layer& layer = *engine.layer(LayerId{0});
    const auto voxels = leaf_voxels(engine.state().snapshot(), engine.state().root(layer.svo), 8);
    ASSERT_GT(voxels.size(), 100u);
    glm::vec3 centre(0.0f);
    for (const LeafVoxel& v : voxels) {
        // p_world = position + R (voxel_size p_layer), by hand.
        const double local[3] = {(v.i + 0.5) * 0.004, (v.j + 0.5) * 0.004, (v.k + 0.5) * 0.004};
        double turned[3];
        rotate(hand_quat(turn), local, turned);
        const glm::vec3 world =
            glm::vec3(0.4f, -0.2f, 0.1f) + glm::vec3(float(turned[0]), float(turned[1]), float(turned[2]));
        ASSERT_LE(glm::length(world - dab.p0), 0.025f + 0.004f) << "a voxel outside the tip, in the world";
        centre += world;
    }
    centre /= float(voxels.size());
    EXPECT_LT(glm::length(centre - dab.p0), 0.004f);
}

TEST(Interchange, AMirroredLayerPaintsEachSegmentTwice) {
    Engine engine(
        test::runtime(),
        {.voxel_state = {.capacity_nodes = 1u << 18}, .memory = {}, .history_bytes = kDefaultHistoryBytes});
    ASSERT_TRUE(engine.run(CreateLayer{"m", {0, 0, 0}, {1, 0, 0, 0}, 0.01f, 7}).ok);
    ASSERT_TRUE(engine.run(SetMirror{0, MirrorPlane{{64, 0, 0}, {1, 0, 0}}}).ok);
    PaintSegment s;
    s.brush.extent = glm::vec3(0.1f);
    s.p0 = {0.3f, 0.5f, 0.5f};
    s.p1 = {0.4f, 0.6f, 0.5f};
    const CommandResult r = engine.run(s);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.segments_applied, 2u);
    const auto voxels =
        leaf_voxels(engine.state().snapshot(), engine.state().root(engine.layer(LayerId{0})->svo), 7);
    size_t left = 0, right = 0;
    for (const LeafVoxel& v : voxels) (v.i < 64 ? left : right)++;
    EXPECT_GT(left, 100u);
    EXPECT_EQ(left, right) << "the mirror image should hold as many voxels";
}

TEST(Interchange, BadCommandsAreRefusedWithAReasonAndPaintNothing) {
    Engine engine(
        test::runtime(),
        {.voxel_state = {.capacity_nodes = 1u << 16}, .memory = {}, .history_bytes = kDefaultHistoryBytes});
    ASSERT_TRUE(engine.run(CreateLayer{"a", {0, 0, 0}, {1, 0, 0, 0}, 0.01f, 6}).ok);
    PaintSegment nan;
    nan.p0 = {std::nanf(""), 0, 0};
    CommandResult r = engine.run(nan);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("NaN"), std::string::npos) << r.error;
    PaintSegment missing;
    missing.layer = LayerId{7};
    EXPECT_NE(engine.run(missing).error.find("no layer 7"), std::string::npos);
    PaintSegment unknown;
    unknown.brush.tool = "nonesuch";
    r = engine.run(unknown);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("unknown tool"), std::string::npos) << r.error;
    EXPECT_TRUE(leaf_voxels(engine.state().snapshot(), engine.state().root(engine.layer(LayerId{0})->svo), 6)
                    .empty());
    PV_EXPECT_VALID(engine.state());
}

TEST(Interchange, TheDemoPaintsBothLayersWithoutARefusal) {
    const ReplayScript script = load_replay(std::string(POLYVOX_SOURCE_DIR) + "/assets/strokes/demo.json");
    Engine engine(test::runtime(), script.engine);
    std::ostringstream log;
    const ReplaySummary s = replay(engine, script, log, false);
    EXPECT_EQ(s.failed, 0u) << log.str();
    ASSERT_EQ(engine.layers().size(), 2u);
    std::ostringstream csv;
    write_voxels_csv(engine, csv);
    std::istringstream lines(csv.str());
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "layer,i,j,k,r,g,b,a");
    std::map<uint32_t, size_t> per_layer;
    std::set<std::string> colours;
    while (std::getline(lines, line)) {
        per_layer[uint32_t(std::stoul(line.substr(0, line.find(','))))]++;
        colours.insert(
            line.substr(line.find(',', line.find(',', line.find(',', line.find(',') + 1) + 1) + 1) + 1));
    }
    EXPECT_GT(per_layer[0], 1000u);
    EXPECT_GT(per_layer[1], 1000u);
    EXPECT_GE(colours.size(), 4u) << "sand, grass, bark, leaves and apples should all be there";
    PV_EXPECT_VALID(engine.state());
}

TEST(Interchange, ACorruptScriptNamesWhereItIsWrong) {
    const auto error_of = [](const std::string& text) {
        try {
            parse_replay(json::parse(text), "script.json");
        } catch (const ReplayError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error_of(R"({"commands": []})").find("not a PolyVox stroke script"), std::string::npos);
    EXPECT_NE(error_of(R"({"polyvox_replay": 1, "commands": [{"stroke": {"points": [[0, 1]]}}]})")
                  .find("/commands/0/stroke/points/0"),
              std::string::npos);
    EXPECT_NE(
        error_of(R"({"polyvox_replay": 1, "commands": [{"paint_it_black": {}}]})").find("unknown command"),
        std::string::npos);
    EXPECT_NE(error_of(R"({"polyvox_replay": 1, "commands": [{"brush": {"size": -1}}]})")
                  .find("must be a number >= 0.0001"),
              std::string::npos);
}

}  // namespace
}  // namespace pv::interchange
