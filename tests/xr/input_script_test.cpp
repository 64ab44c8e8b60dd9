#include "polyvox/input/input_script.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

const char* kTimeline = R"({
  "keys": [
    {"t": 0.0, "head": {"p": [0, 1.6, 0]}, "right": {"grip": {"p": [0, 1, 0]}, "trigger": 0.0}},
    {"t": 1.0, "head": {"p": [1, 1.6, 0], "q": [0, 0.7071068, 0, 0.7071068]},
     "right": {"grip": {"p": [1, 1, 0]}, "trigger": 1.0, "menu_click": true}},
    {"t": 2.0, "left": {"valid": false}}
  ]})";

TEST(InputTimeline, InterpolatesPosesAndValuesLinearly) {
    const auto tl = pv::input::InputTimeline::parse(kTimeline);
    ASSERT_EQ(tl.keys().size(), 3u);
    EXPECT_DOUBLE_EQ(tl.duration(), 2.0);
    const auto mid = tl.sample(0.5);
    EXPECT_NEAR(mid.head.position.x, 0.5f, 1e-6f);
    EXPECT_NEAR(mid.hand(pv::input::Hand::kRight).grip.position.x, 0.5f, 1e-6f);
    EXPECT_NEAR(mid.hand(pv::input::Hand::kRight).trigger, 0.5f, 1e-6f);
    EXPECT_FALSE(mid.hand(pv::input::Hand::kRight).menu_click);  // booleans from the earlier key
    // Half of a 90 degree turn.
    EXPECT_NEAR(glm::degrees(glm::angle(mid.head.orientation)), 45.0f, 1e-3f);
}

TEST(InputTimeline, MissingFieldsCarryOverAndAimFollowsGrip) {
    const auto tl = pv::input::InputTimeline::parse(kTimeline);
    const auto& last = tl.keys()[2].state;
    EXPECT_FLOAT_EQ(last.head.position.x, 1.0f);
    EXPECT_TRUE(last.hand(pv::input::Hand::kRight).menu_click);
    EXPECT_FALSE(last.hand(pv::input::Hand::kLeft).grip_valid);
    EXPECT_FLOAT_EQ(last.hand(pv::input::Hand::kRight).aim.position.x, 1.0f);
    // Clamped at both ends.
    EXPECT_FLOAT_EQ(tl.sample(-1.0).head.position.x, 0.0f);
    EXPECT_FALSE(tl.sample(5.0).hand(pv::input::Hand::kLeft).grip_valid);
}

TEST(InputTimeline, StepHoldsEachKey) {
    const std::string text = R"({"interpolation": "step", "keys": [{"t": 0, "right": {"trigger": 0.2}},
                                  {"t": 1, "right": {"trigger": 0.9}}]})";
    const auto tl = pv::input::InputTimeline::parse(text);
    EXPECT_FLOAT_EQ(tl.sample(0.99).hand(pv::input::Hand::kRight).trigger, 0.2f);
    EXPECT_FLOAT_EQ(tl.sample(1.0).hand(pv::input::Hand::kRight).trigger, 0.9f);
}

TEST(InputTimeline, BadFilesSayWhatIsWrong) {
    auto message = [](const std::string& text) {
        try {
            pv::input::InputTimeline::parse(text, "t.json");
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("{").find("t.json: not JSON"), std::string::npos);
    EXPECT_NE(message(R"({"keys": []})").find("non-empty \"keys\""), std::string::npos);
    EXPECT_NE(message(R"({"keys": [{"t": 1}, {"t": 0.5}]})").find("/keys/1/t: must be greater"),
              std::string::npos);
    EXPECT_NE(message(R"({"keys": [{"t": 0, "head": {"p": [1, 2]}}]})").find("/keys/0/head/p"),
              std::string::npos);
    EXPECT_NE(message(R"({"interpolation": "cubic", "keys": [{"t": 0}]})").find("\"cubic\""),
              std::string::npos);
    EXPECT_THROW(pv::input::InputTimeline::load("/nonexistent/timeline.json"), std::invalid_argument);
}

TEST(InputLog, LineRoundTrips) {
    pv::input::InputFrame f = pv::input::InputTimeline::parse(kTimeline).sample(1.0);
    f.frame = 42;
    f.source = pv::input::InputSource::kOpenXr;
    f.hand(pv::input::Hand::kLeft).trackpad = {0.25f, -0.5f};
    f.hand(pv::input::Hand::kLeft).trackpad_touch = true;
    const auto e = pv::input::parse_input_log_line(pv::input::input_log_line(f, "FOCUSED", "idle", "begin"));
    EXPECT_EQ(e.state, "FOCUSED");
    EXPECT_EQ(e.frame.frame, 42u);
    EXPECT_EQ(e.frame.source, pv::input::InputSource::kOpenXr);
    EXPECT_FLOAT_EQ(e.frame.head.position.x, 1.0f);
    EXPECT_NEAR(e.frame.head.orientation.y, 0.7071068f, 1e-6f);
    EXPECT_FLOAT_EQ(e.frame.hand(pv::input::Hand::kLeft).trackpad.y, -0.5f);
    EXPECT_TRUE(e.frame.hand(pv::input::Hand::kLeft).trackpad_touch);
    EXPECT_TRUE(e.frame.hand(pv::input::Hand::kRight).menu_click);
    EXPECT_FLOAT_EQ(e.frame.hand(pv::input::Hand::kRight).trigger, 1.0f);
    EXPECT_THROW(pv::input::parse_input_log_line("{\"frame\": 1}"), std::invalid_argument);
}

TEST(InputTimeline, TheEndToEndScriptLoadsAndEveryKeyDiffers) {
    const auto tl = pv::input::InputTimeline::load(POLYVOX_SOURCE_DIR "/assets/input/xr-e2e.json");
    ASSERT_GE(tl.keys().size(), 4u);
    EXPECT_TRUE(tl.step());
    // Keys must be told apart by the checker: consecutive states differ.
    for (size_t i = 1; i < tl.keys().size(); ++i) {
        const auto a = pv::input::input_log_line(tl.keys()[i - 1].state, "");
        const auto b = pv::input::input_log_line(tl.keys()[i].state, "");
        EXPECT_NE(a.substr(a.find("\"head\"")), b.substr(b.find("\"head\""))) << "key " << i;
    }
}

}  // namespace
