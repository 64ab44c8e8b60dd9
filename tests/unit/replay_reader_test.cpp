// replay_reader_test.cpp — the stroke-script reader (src/interchange/replay.cpp) against
// hand-written bad scripts: every unknown field, wrong type and out-of-range number is one
// error naming the file and the JSON pointer, with the range stated and the number as %g prints
// it. No device: parse_replay only reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "polyvox/interchange/replay.h"

namespace pv::interchange {
namespace {

using nlohmann::json;

// The error parse_replay gives for `commands` (the text of the "commands" array) and the rest
// of the top level, or "no error".
std::string error_of(const std::string& text) {
    try {
        parse_replay(json::parse(text), "s.json");
    } catch (const ReplayError& e) {
        return e.what();
    }
    return "no error";
}
bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }
std::string command_error(const std::string& commands) {
    return error_of(R"({"polyvox_replay": 1, "commands": [)" + commands + "]}");
}

TEST(ReplayReader, UnknownFieldsAreErrorsWithTheirPointer) {
    EXPECT_EQ(command_error(R"({"brush": {"tool": "add", "sise": 0.1}})"),
              "s.json: /commands/0/brush/sise: unknown field \"sise\" (allowed: tool, size, extent, shape, "
              "colour, params)");
    EXPECT_PRED2(starts_with, command_error(R"({"new_layer": {"dept": 7}})"),
                 "s.json: /commands/0/new_layer/dept: unknown field \"dept\" (allowed: name, ");
    EXPECT_NE(command_error(R"({"stroke": {"points": [[0, 0, 0]], "colour": [1, 0, 0, 1]}})")
                  .find("s.json: /commands/0/stroke/colour: unknown field \"colour\""),
              std::string::npos);
    EXPECT_NE(error_of(R"({"polyvox_replay": 1, "memory": {"capacity": 5}, "commands": []})")
                  .find("s.json: /memory/capacity: unknown field"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"polyvox_replay": 1, "comands": []})").find("s.json: /comands: unknown field"),
              std::string::npos);
    // Keys with '/' and '~' are escaped as RFC 6901 says.
    EXPECT_NE(
        error_of(R"({"polyvox_replay": 1, "a/b~c": 1, "commands": []})").find("s.json: /a~1b~0c: unknown"),
        std::string::npos);
}

TEST(ReplayReader, WrongTypesNameThePointerNotTheLibrary) {
    EXPECT_EQ(command_error(R"({"new_layer": 5})"),
              "s.json: /commands/0/new_layer: must be an object, not a number");
    EXPECT_EQ(command_error(R"({"new_layer": {"name": 5}})"),
              "s.json: /commands/0/new_layer/name: must be a string, not 5");
    EXPECT_EQ(command_error(R"({"brush": {"tool": 5}})"),
              "s.json: /commands/0/brush/tool: must be a string, not 5");
    EXPECT_EQ(command_error(R"({"brush": {"shape": "cone"}})"),
              "s.json: /commands/0/brush/shape: must be \"ellipsoid\" or \"box\", not \"cone\"");
    EXPECT_EQ(command_error(R"({"stroke": {"points": [[0, "1", 0]]}})"),
              "s.json: /commands/0/stroke/points/0/1: must be a number >= -10000 and <= 10000, not \"1\"");
    EXPECT_EQ(command_error(R"({"stroke": {"points": [[0, 1]]}})"),
              "s.json: /commands/0/stroke/points/0: must hold 3 elements, not 2");
    EXPECT_EQ(command_error(R"({"select": "0"})"),
              "s.json: /commands/0/select: must be an integer from 0 to 65535, not \"0\"");
    EXPECT_EQ(error_of(R"({"polyvox_replay": 1, "about": ["x"], "commands": []})"),
              "s.json: /about: must be a string, not an array");
    EXPECT_EQ(error_of(R"({"polyvox_replay": 2, "commands": []})"),
              "s.json: /polyvox_replay: must be 1 (the only version this PolyVox reads), not 2");
    EXPECT_EQ(command_error(R"({"stroke": {}, "brush": {}})"),
              "s.json: /commands/0: must be an object with one key (the command), not 2 keys");
    EXPECT_NE(command_error(R"({"paint_it_black": {}})")
                  .find("s.json: /commands/0/paint_it_black: unknown command"),
              std::string::npos);
}

TEST(ReplayReader, IntegersAreCheckedBeforeTheyAreConverted) {
    EXPECT_EQ(command_error(R"({"new_layer": {"depth": -1}})"),
              "s.json: /commands/0/new_layer/depth: must be an integer from 1 to 20, not -1");
    EXPECT_EQ(command_error(R"({"new_layer": {"depth": 1.5}})"),
              "s.json: /commands/0/new_layer/depth: must be an integer from 1 to 20, not 1.5");
    EXPECT_EQ(command_error(R"({"new_layer": {"depth": 21}})"),
              "s.json: /commands/0/new_layer/depth: must be an integer from 1 to 20, not 21");
    EXPECT_EQ(command_error(R"({"select": 4294967296})"),
              "s.json: /commands/0/select: must be an integer from 0 to 65535, not 4294967296");
    EXPECT_EQ(
        error_of(R"({"polyvox_replay": 1, "memory": {"capacity_nodes": 1099511627776}, "commands": []})"),
        "s.json: /memory/capacity_nodes: must be an integer from 0 to 4294967294, not 1099511627776");
    EXPECT_EQ(error_of(R"({"polyvox_replay": 1, "memory": {"max_capacity_nodes": 1e30}, "commands": []})"),
              "s.json: /memory/max_capacity_nodes: must be an integer from 0 to 4294967294, not 1e30");
    EXPECT_EQ(command_error(R"({"delete": 18446744073709551615})"),
              "s.json: /commands/0/delete: must be an integer from 0 to 65535, not 18446744073709551615");
    // An integral float is an integer.
    const ReplayScript s = parse_replay(
        json::parse(
            R"({"polyvox_replay": 1, "memory": {"capacity_nodes": 4096.0}, "commands": [{"new_layer": {"depth": 7.0}}]})"),
        "s.json");
    EXPECT_EQ(s.engine.voxel_state.capacity_nodes, 4096u);
    EXPECT_EQ(std::get<CreateLayer>(s.commands.at(0)).depth, 7u);
}

TEST(ReplayReader, FloatsAreFiniteAndInTheirDocumentedRanges) {
    EXPECT_EQ(command_error(R"({"brush": {"size": 1e308}})"),
              "s.json: /commands/0/brush/size: must be a number >= 0.0001 and <= 10, not 1e308");
    EXPECT_EQ(command_error(R"({"brush": {"size": -1}})"),
              "s.json: /commands/0/brush/size: must be a number >= 0.0001 and <= 10, not -1");
    EXPECT_EQ(command_error(R"({"brush": {"extent": [0.1, 0, 0.1]}})"),
              "s.json: /commands/0/brush/extent/1: must be a number >= 0.0001 and <= 10, not 0");
    EXPECT_EQ(command_error(R"({"brush": {"size": 0.1, "extent": [0.1, 0.1, 0.1]}})"),
              "s.json: /commands/0/brush/extent: give \"size\" or \"extent\", not both");
    EXPECT_EQ(command_error(R"({"brush": {"colour": [1, 0.5, -0.1, 1]}})"),
              "s.json: /commands/0/brush/colour/2: must be a number >= 0 and <= 1, not -0.1");
    EXPECT_EQ(command_error(R"({"brush": {"params": [0, 0, 1e300, 0]}})"),
              "s.json: /commands/0/brush/params/2: must be a number >= -1e6 and <= 1e6, not 1e300");
    EXPECT_EQ(command_error(R"({"new_layer": {"position": [1e39, 0, 0]}})"),
              "s.json: /commands/0/new_layer/position/0: must be a number >= -10000 and <= 10000, not 1e39");
    EXPECT_EQ(command_error(R"({"new_layer": {"voxel_size": 3e38}})"),
              "s.json: /commands/0/new_layer/voxel_size: must be a number >= 1e-6 and <= 100, not 3e38");
    EXPECT_EQ(command_error(R"({"stroke": {"points": [[0, 0, 0]], "weight": 9}})"),
              "s.json: /commands/0/stroke/weight: must be a number >= 0 and <= 1, not 9");
    EXPECT_EQ(command_error(R"({"mirror": {"layer": 0, "normal": [0, 0, 0]}})"),
              "s.json: /commands/0/mirror/normal: the mirror's normal must not be zero");
    EXPECT_NE(command_error(R"({"mirror": {"layer": 0, "point": [1, 2, 3]}})")
                  .find("s.json: /commands/0/mirror/point: a mirror's point needs a \"normal\""),
              std::string::npos);
    EXPECT_EQ(command_error(R"({"move": {"layer": 0, "position": [0, 0, 0]}})"),
              "s.json: /commands/0/move: missing \"voxel_size\"");
}

TEST(ReplayReader, QuaternionsFarFromUnitLengthAreRefused) {
    EXPECT_EQ(command_error(R"({"new_layer": {"orientation": [2, 0, 0, 0]}})"),
              "s.json: /commands/0/new_layer/orientation: is not a unit quaternion (length 2); "
              "[w, x, y, z] must have a length from 0.9 to 1.1");
    EXPECT_NE(command_error(R"({"stroke": {"points": [[0, 0, 0]], "orientation": [0, 0, 0, 0]}})")
                  .find("/commands/0/stroke/orientation: is not a unit quaternion (length 0)"),
              std::string::npos);
    // Near unit length is normalised.
    const ReplayScript s = parse_replay(
        json::parse(
            R"({"polyvox_replay": 1, "commands": [{"new_layer": {"orientation": [1.05, 0, 0, 0]}}]})"),
        "s.json");
    EXPECT_FLOAT_EQ(std::get<CreateLayer>(s.commands.at(0)).orientation.w, 1.0f);
}

TEST(ReplayReader, NamesAndToolsFollowTheSceneWritersRules) {
    EXPECT_EQ(command_error(R"({"brush": {"tool": "../../etc/passwd"}})"),
              "s.json: /commands/0/brush/tool: must be a tool name (a file of kernels/tools: letters, "
              "digits, _ and -), "
              "not \"../../etc/passwd\"");
    EXPECT_EQ(command_error(R"({"new_layer": {"name": "a\u001b[2Jb"}})"),
              "s.json: /commands/0/new_layer/name: must not hold control characters (\"a\\x1B[2Jb\")");
    EXPECT_EQ(command_error(R"({"new_layer": {"name": ")" + std::string(4097, 'n') + R"("}})"),
              "s.json: /commands/0/new_layer/name: must be at most 4096 bytes long, not 4097");
    // An escape code in a key is printed escaped too.
    EXPECT_PRED2(starts_with, error_of("{\"polyvox_replay\": 1, \"\\u001b[31m\": 1, \"commands\": []}"),
                 "s.json: /\\x1B[31m: unknown field \"\\x1B[31m\"");
}

TEST(ReplayReader, CountsAreBounded) {
    std::string many;
    for (size_t i = 0; i <= kMaxScriptCommands; ++i) many += std::string(i ? "," : "") + R"({"select": 0})";
    EXPECT_EQ(command_error(many), "s.json: /commands: must hold 0 to 100000 elements, not 100001");
    std::string points;
    for (size_t i = 0; i <= kMaxStrokePoints; ++i) points += std::string(i ? "," : "") + "[0, 0, 0]";
    EXPECT_EQ(command_error(R"({"stroke": {"points": [)" + points + "]}}"),
              "s.json: /commands/0/stroke/points: must hold 1 to 100000 elements, not 100001");
    EXPECT_EQ(command_error(R"({"stroke": {"points": []}})"),
              "s.json: /commands/0/stroke/points: must hold 1 to 100000 elements, not 0");
    // 0.1 mm tip, 20 000 steps of 6.5 mm: 65 pieces each, 1.3 million segments: refused while
    // they are made, not after.
    std::string steps;
    for (int i = 0; i < 20000; ++i)
        steps += std::string(i ? "," : "") + (i % 2 ? "[0.1065, 0.1, 0.1]" : "[0.1, 0.1, 0.1]");
    const std::string e =
        command_error(R"({"brush": {"size": 0.0002}}, {"stroke": {"points": [)" + steps + "]}}");
    EXPECT_NE(e.find("s.json: /commands/1/stroke/points: with this stroke the script makes more than 1048576 "
                     "segments"),
              std::string::npos)
        << e;
}

TEST(ReplayReader, WhatTheFileIsDecidesHowItIsRead) {
    EXPECT_EQ(error_of(R"({"commands": []})"),
              "s.json: not a PolyVox stroke script: no \"polyvox_replay\" version field (docs/replay.md)");
    EXPECT_EQ(error_of(R"({"keys": [{"t": 0}]})"),
              "s.json: is an input timeline (docs/xr.md), not a PolyVox stroke script");

    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "pv_replay_reader_test";
    std::filesystem::create_directories(folder);
    const auto write = [&](const char* name, const std::string& text) {
        std::ofstream(folder / name) << text;
        return (folder / name).string();
    };
    const auto kind_error = [](const std::string& path) {
        try {
            replay_file_kind(path);
        } catch (const ReplayError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(replay_file_kind(write("s.json", R"({"polyvox_replay": 1, "commands": []})")),
              ReplayFileKind::kStrokeScript);
    EXPECT_EQ(replay_file_kind(write("t.json", R"({"keys": [{"t": 0}]})")), ReplayFileKind::kInputTimeline);
    const std::string no_version = write("v.json", R"({"commands": []})");
    EXPECT_EQ(kind_error(no_version), no_version +
                                          ": not a PolyVox stroke script: it has \"commands\" but no "
                                          "\"polyvox_replay\" version field (docs/replay.md)");
    const std::string neither = write("n.json", "[1, 2]");
    EXPECT_EQ(kind_error(neither),
              neither +
                  ": neither a stroke script (no \"polyvox_replay\" version field, "
                  "docs/replay.md) nor an input timeline (no \"keys\" array, docs/xr.md); "
                  "it is an array, not an object");
    const std::string syntax =
        write("x.json", "{\"polyvox_replay\": 1,\n \"commands\": [\n  {\"stroke\": }\n ]}");
    EXPECT_PRED2(starts_with, kind_error(syntax), syntax + ": not JSON at line 3, column 14: syntax error");
    EXPECT_NE(kind_error(folder.string()).find("is a folder, not a regular file"), std::string::npos);
    std::filesystem::remove_all(folder);
}

// Tool parameters by name, resolved against the tool file's @param lines (docs/tools.md): smooth
// and move declare falloff 0..1, default 0.5; add declares none.
glm::vec4 brush_params(const ReplayScript& s, size_t command) {
    if (const auto* b = std::get_if<SetBrush>(&s.commands.at(command))) return b->brush.params;
    return std::get<PaintSegment>(s.commands.at(command)).brush.params;
}
ReplayScript script_of(const std::string& commands) {
    return parse_replay(json::parse(R"({"polyvox_replay": 1, "commands": [)" + commands + "]}"), "s.json");
}

TEST(ReplayReader, ParamsByNameTakeTheToolsRangesAndDefaults) {
    // Naming a tool gives its defaults; an object sets the parameters it names, the rest their
    // defaults; an array sets all four as given.
    const ReplayScript s = script_of(R"(
        {"brush": {"tool": "smooth"}},
        {"brush": {"params": {"falloff": 0.25}}},
        {"brush": {"params": {}}},
        {"brush": {"tool": "move", "params": [0.75, 2, 3, 4]}},
        {"brush": {"tool": "add"}},
        {"brush": {"tool": "move"}},
        {"stroke": {"points": [[0, 0, 0]], "params": {"falloff": 0}}},
        {"stroke": {"points": [[0, 0, 0]]}},
        {"stroke": {"points": [[0, 0, 0]], "brush": {"tool": "smooth", "params": {"falloff": 1}}}})");
    EXPECT_EQ(brush_params(s, 0), glm::vec4(0.5f, 0, 0, 0));
    EXPECT_EQ(brush_params(s, 1), glm::vec4(0.25f, 0, 0, 0));
    EXPECT_EQ(brush_params(s, 2), glm::vec4(0.5f, 0, 0, 0));
    EXPECT_EQ(brush_params(s, 3), glm::vec4(0.75f, 2, 3, 4));
    EXPECT_EQ(brush_params(s, 4), glm::vec4(0.0f));
    EXPECT_EQ(brush_params(s, 5), glm::vec4(0.5f, 0, 0, 0));
    EXPECT_EQ(brush_params(s, 6), glm::vec4(0.0f));           // the stroke's own
    EXPECT_EQ(brush_params(s, 7), glm::vec4(0.5f, 0, 0, 0));  // the brush's again
    EXPECT_EQ(brush_params(s, 8), glm::vec4(1.0f, 0, 0, 0));
    EXPECT_EQ(std::get<PaintSegment>(s.commands.at(8)).brush.tool, "smooth");
}

TEST(ReplayReader, ParamsByNameThatTheToolLacksOrOutOfRangeNameTheStroke) {
    EXPECT_EQ(command_error(R"({"brush": {"tool": "smooth", "params": {"fallof": 0.3}}})"),
              "s.json: /commands/0/brush/params/fallof: the tool \"smooth\" has no parameter \"fallof\" (its "
              "parameters: falloff)");
    EXPECT_EQ(
        command_error(
            R"({"brush": {"tool": "move"}}, {"stroke": {"points": [[0, 0, 0]], "params": {"falloff": 2}}})"),
        "s.json: /commands/1/stroke/params/falloff: must be a number >= 0 and <= 1, not 2");
    EXPECT_EQ(command_error(R"({"stroke": {"points": [[0, 0, 0]], "params": {"falloff": 0.5}}})"),
              "s.json: /commands/0/stroke/params/falloff: the tool \"add\" has no parameter \"falloff\" (it "
              "declares none)");
    EXPECT_EQ(command_error(R"({"brush": {"tool": "smooth", "params": {"falloff": "soft"}}})"),
              "s.json: /commands/0/brush/params/falloff: must be a number >= 0 and <= 1, not \"soft\"");
    EXPECT_EQ(command_error(R"({"brush": {"params": 5}})"),
              "s.json: /commands/0/brush/params: must be an array of 4 numbers or an object of the tool's "
              "parameters by name, not a number");
    EXPECT_EQ(command_error(
                  R"({"stroke": {"points": [[0, 0, 0]], "brush": {"params": [0, 0, 0, 0]}, "params": {}}})"),
              "s.json: /commands/0/stroke/params: give the stroke's \"params\" or its brush's, not both");
    EXPECT_PRED2(
        starts_with, command_error(R"({"brush": {"tool": "carve", "params": {"depth": 1}}})"),
        "s.json: /commands/0/brush/params: names parameters of the tool \"carve\", which has no header "
        "to declare them: unknown tool \"carve\" (no kernels/tools/carve.cl); tools: add, ");
    // Without parameters by name an unknown tool is the painting's error, not the reader's.
    EXPECT_EQ(command_error(R"({"brush": {"tool": "carve"}})"), "no error");
}

TEST(ReplayReader, TheCommittedScriptsAreValid) {
    for (const char* name : {"demo.json", "sphere.json"}) {
        const ReplayScript s = load_replay(std::string(POLYVOX_SOURCE_DIR) + "/assets/strokes/" + name);
        EXPECT_GT(s.strokes, 0u) << name;
        EXPECT_EQ(s.sources.size(), s.commands.size()) << name;
    }
}

}  // namespace
}  // namespace pv::interchange
