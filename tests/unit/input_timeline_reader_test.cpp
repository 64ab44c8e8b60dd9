// input_timeline_reader_test.cpp — the input-timeline reader (src/input/input_script.cpp) against
// hand-written bad timelines: times finite, non-negative, increasing and at most an hour; every
// field known; every value in range; errors naming the file and the JSON pointer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "polyvox/input/input_script.h"

namespace pv::input {
namespace {

std::string error_of(const std::string& text) {
    try {
        InputTimeline::parse(text, "t.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}
std::string key_error(const std::string& key) { return error_of(R"({"keys": [)" + key + "]}"); }

TEST(InputTimelineReader, TimesAreBoundedAndIncreasing) {
    EXPECT_EQ(error_of(R"({"keys": [{"t": 0}, {"t": 1e6}]})"),
              "t.json: /keys/1/t: must be a number >= 0 and <= 3600, not 1e6");
    EXPECT_EQ(error_of(R"({"keys": [{"t": 0}, {"t": 1e12}]})"),
              "t.json: /keys/1/t: must be a number >= 0 and <= 3600, not 1e12");
    EXPECT_EQ(key_error(R"({"t": -0.5})"), "t.json: /keys/0/t: must be a number >= 0 and <= 3600, not -0.5");
    EXPECT_EQ(key_error(R"({"t": 1e400})"),
              "t.json: not JSON at line 1, column 17: the number 1e400 is beyond the range of a double");
    EXPECT_EQ(key_error(R"({"t": "1"})"), "t.json: /keys/0/t: must be a number >= 0 and <= 3600, not \"1\"");
    EXPECT_EQ(key_error(R"({"head": {}})"), "t.json: /keys/0: missing \"t\"");
    EXPECT_EQ(error_of(R"({"keys": [{"t": 1}, {"t": 1}]})"),
              "t.json: /keys/1/t: must be greater than the key before's (1), not 1");
    EXPECT_DOUBLE_EQ(InputTimeline::parse(R"({"keys": [{"t": 0}, {"t": 3600}]})").duration(), 3600.0);
}

TEST(InputTimelineReader, EveryFieldIsKnown) {
    EXPECT_EQ(key_error(R"({"t": 0, "right": {"triger": 1}})").substr(0, 49),
              "t.json: /keys/0/right/triger: unknown field \"trig");
    EXPECT_NE(key_error(R"({"t": 0, "hed": {}})").find("t.json: /keys/0/hed: unknown field \"hed\""),
              std::string::npos);
    EXPECT_NE(key_error(R"({"t": 0, "head": {"p": [0, 1, 0], "r": 1}})")
                  .find("t.json: /keys/0/head/r: unknown field"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"keys": [{"t": 0}], "interpolate": "step"})")
                  .find("t.json: /interpolate: unknown field"),
              std::string::npos);
    EXPECT_EQ(error_of(R"({"interpolation": "cubic", "keys": [{"t": 0}]})"),
              "t.json: /interpolation: must be \"linear\" or \"step\", not \"cubic\"");
    EXPECT_EQ(error_of(R"({"keys": []})"),
              "t.json: /keys: needs a non-empty \"keys\" array (at least one key)");
    EXPECT_EQ(error_of(R"({"commands": []})"),
              "t.json: needs a non-empty \"keys\" array (an input timeline, docs/xr.md)");
}

TEST(InputTimelineReader, ValuesAreInRange) {
    EXPECT_EQ(key_error(R"({"t": 0, "right": {"trigger": 5}})"),
              "t.json: /keys/0/right/trigger: must be a number >= 0 and <= 1, not 5");
    EXPECT_EQ(key_error(R"({"t": 0, "left": {"trackpad": [0, -2]}})"),
              "t.json: /keys/0/left/trackpad/1: must be a number >= -1 and <= 1, not -2");
    EXPECT_EQ(key_error(R"({"t": 0, "head": {"p": [0, 1e39, 0]}})"),
              "t.json: /keys/0/head/p/1: must be a number >= -10000 and <= 10000, not 1e39");
    EXPECT_EQ(key_error(R"({"t": 0, "head": {"q": [0, 0, 0, 2]}})"),
              "t.json: /keys/0/head/q: is not a unit quaternion (length 2); [x, y, z, w] must have a length "
              "from 0.9 to 1.1");
    EXPECT_EQ(key_error(R"({"t": 0, "left": {"grip": {"q": [0, 0, 0, 0]}}})").substr(0, 58),
              "t.json: /keys/0/left/grip/q: is not a unit quaternion (len");
    EXPECT_EQ(key_error(R"({"t": 0, "left": {"grip_click": 1}})"),
              "t.json: /keys/0/left/grip_click: must be true or false, not 1");
    EXPECT_EQ(key_error(R"({"t": 0, "head_valid": "yes"})"),
              "t.json: /keys/0/head_valid: must be true or false, not \"yes\"");
    EXPECT_EQ(key_error(R"({"t": 0, "left": 3})"), "t.json: /keys/0/left: must be an object, not a number");
}

TEST(InputTimelineReader, SyntaxErrorsSayLineAndColumn) {
    EXPECT_EQ(error_of("{\"keys\": [\n {\"t\": 0},\n {\"t\": 1,}\n]}").substr(0, 42),
              "t.json: not JSON at line 3, column 10: syn");
}

TEST(InputTimelineReader, TheFileIsBoundedAndRegular) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "pv_timeline_reader_test";
    std::filesystem::create_directories(folder);
    const auto load_error = [](const std::string& path) {
        try {
            InputTimeline::load(path);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string big = (folder / "big.json").string();
    {
        std::ofstream out(big);
        out << R"({"keys": [{"t": 0}])" << std::string(kMaxTimelineBytes, ' ') << "}";
    }
    EXPECT_EQ(load_error(big), big + ": the input timeline is " + std::to_string(kMaxTimelineBytes + 20) +
                                   " bytes; the limit is " + std::to_string(kMaxTimelineBytes) + " bytes");
    EXPECT_NE(load_error(folder.string()).find("is a folder, not a regular file"), std::string::npos);
    std::string keys;
    for (size_t i = 0; i <= kMaxTimelineKeys; ++i)
        keys += std::string(i ? "," : "") + "{\"t\": " + std::to_string(double(i) * 0.01) + "}";
    EXPECT_EQ(error_of(R"({"keys": [)" + keys + "]}"),
              "t.json: /keys: must hold 1 to 100000 elements, not 100001");
    std::filesystem::remove_all(folder);
}

TEST(InputTimelineReader, TheCommittedTimelinesAreValid) {
    for (const char* name : {"xr-e2e.json", "crash-strokes.json"}) {
        const InputTimeline t =
            InputTimeline::load(std::string(POLYVOX_SOURCE_DIR) + "/assets/input/" + name);
        EXPECT_GT(t.keys().size(), 1u) << name;
    }
    EXPECT_EQ(InputTimeline::load(std::string(POLYVOX_SOURCE_DIR) + "/tests/crash/empty-timeline.json")
                  .keys()
                  .size(),
              1u);
}

TEST(InputTimelineReader, SamplingFarBeyondTheEndDoesNotOverflow) {
    const InputTimeline t = InputTimeline::parse(R"({"keys": [{"t": 0}, {"t": 1}]})");
    EXPECT_GT(t.sample(1e300).time_ns, int64_t{0});
    EXPECT_EQ(t.sample(-1e300).time_ns, int64_t{0}) << "before the first key: the first key";
    EXPECT_EQ(t.sample(std::nan("")).time_ns, int64_t{0});
}

}  // namespace
}  // namespace pv::input
