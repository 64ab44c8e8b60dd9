// Stroke scripts and the Engine from the artist's side: new_layer selects the layer it makes, a
// stroke that changes nothing is reported, tool parameters by name reach the tool, bad
// orientations are refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/replay.h"
#include "polyvox/voxel_state/leaf_voxels.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

size_t layer_voxels(Engine& e, size_t index) {
    const Layer& l = e.layers().at(index);
    return leaf_voxels(e.state().snapshot(), e.state().root(l.svo), e.state().depth(l.svo)).size();
}

TEST(ScriptEngine, NewLayerSelectsTheLayerItCreates) {
    // Layer 1 lies far from layer 0: a stroke in it cannot touch layer 0's cube.
    const ReplayScript s = parse_replay(nlohmann::json::parse(R"({
      "polyvox_replay": 1,
      "commands": [
        {"new_layer": {"name": "First", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 6}},
        {"new_layer": {"name": "Second", "position": [5, 0, 0], "voxel_size": 0.01, "depth": 6}},
        {"brush": {"tool": "add", "size": 0.1}},
        {"stroke": {"points": [[5.3, 0.3, 0.3], [5.35, 0.3, 0.3]]}}
      ]})"),
                                        "inline");
    Engine engine(test::runtime());
    std::ostringstream log;
    const ReplaySummary summary = replay(engine, s, log, false);
    EXPECT_EQ(summary.failed, 0u) << log.str();
    EXPECT_EQ(layer_voxels(engine, 0), 0u);
    EXPECT_GT(layer_voxels(engine, 1), 100u) << "the stroke went to the layer new_layer made";
    EXPECT_EQ(log.str().find("changed no voxel"), std::string::npos) << log.str();
}

TEST(ScriptEngine, AStrokeThatChangesNothingIsReported) {
    const ReplayScript s = parse_replay(nlohmann::json::parse(R"({
      "polyvox_replay": 1,
      "commands": [
        {"new_layer": {"name": "Canvas", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 6}},
        {"brush": {"tool": "add", "size": 0.1}},
        {"stroke": {"points": [[3, 3, 3], [3.1, 3, 3]]}},
        {"brush": {"tool": "paint", "size": 0.1}},
        {"stroke": {"points": [[0.3, 0.3, 0.3]]}}
      ]})"),
                                        "inline");
    Engine engine(test::runtime());
    std::ostringstream log;
    replay(engine, s, log, false);
    const std::string text = log.str();
    size_t warnings = 0;
    for (size_t at = text.find("changed no voxel"); at != std::string::npos;
         at = text.find("changed no voxel", at + 1))
        ++warnings;
    EXPECT_EQ(warnings, 2u) << "outside the layer, and paint on empty space: " << text;
    EXPECT_NE(text.find("\"Canvas\""), std::string::npos) << text;
    EXPECT_EQ(engine.history().undo_count(), 1u)
        << "only the layer's creation; empty strokes are no undo steps";
}

// A script's parameters by name reach the tool: a lone voxel 3 voxels from the centre of a smooth
// dab of radius 4 (r^2 = 9/16) survives at falloff 1 (strength 7/16) and goes at the default 0.5
// (strength 0.72; the numbers are worked in reference_tools_test).
TEST(ScriptEngine, ToolParametersByNameReachTheTool) {
    const auto voxels_after = [](const std::string& smooth) {
        const ReplayScript s = parse_replay(nlohmann::json::parse(R"({
          "polyvox_replay": 1,
          "commands": [
            {"new_layer": {"name": "Canvas", "position": [0, 0, 0], "voxel_size": 0.01, "depth": 6}},
            {"brush": {"tool": "add", "size": 0.005}},
            {"stroke": {"points": [[0.105, 0.105, 0.105]]}},
            )" + smooth + R"(
          ]})"),
                                            "inline");
        Engine engine(test::runtime());
        std::ostringstream log;
        EXPECT_EQ(replay(engine, s, log, false).failed, 0u) << log.str();
        return layer_voxels(engine, 0);
    };
    EXPECT_EQ(voxels_after(R"({"brush": {"tool": "smooth", "size": 0.08}},
                               {"stroke": {"points": [[0.135, 0.105, 0.105]], "params": {"falloff": 1}}})"),
              1u);
    EXPECT_EQ(voxels_after(R"({"brush": {"tool": "smooth", "size": 0.08}},
                               {"stroke": {"points": [[0.135, 0.105, 0.105]]}})"),
              0u);
}

TEST(ScriptEngine, AnOrientationFarFromUnitLengthIsRefused) {
    Engine engine(test::runtime());
    ASSERT_TRUE(engine.run(CreateLayer{"Canvas", {0, 0, 0}, {1, 0, 0, 0}, 0.01f, 6}).ok);
    PaintSegment p;
    p.layer = LayerId{0};
    p.p0 = p.p1 = {0.3f, 0.3f, 0.3f};
    p.phase = PV_PHASE_BEGIN;
    p.orientation = glm::quat(2.0f, 0.0f, 0.0f, 0.0f);
    const CommandResult r = engine.run(p);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("unit quaternion"), std::string::npos) << r.error;
    EXPECT_EQ(layer_voxels(engine, 0), 0u);
}

}  // namespace
}  // namespace pv::interchange
