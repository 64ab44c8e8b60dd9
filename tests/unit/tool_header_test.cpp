// tool_header_test.cpp — the tool-header parser (tool_header.h) on hand-written headers: what a
// header declares, every error naming the file and the line, and the parameter helpers. No device.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "polyvox/yggdrasil/tool_header.h"

namespace pv {
namespace {

constexpr const char* kPath = "kernels/tools/x.cl";

// The ToolBuildError parse_tool_header gives for `source`, or "no error".
std::string header_error(const std::string& source) {
    try {
        parse_tool_header(source, kPath);
    } catch (const ToolBuildError& e) {
        return e.what();
    }
    return "no error";
}

TEST(ToolHeader, ReadsTheWeightAndTheParametersInOrder) {
    const ToolHeader h = parse_tool_header(
        "// @weight strength\n"
        "// @param falloff 0 1 0.5 how soft the edge is\n"
        "//   @param  reach -2.5 4e1 -2.5\n"
        "// a plain comment line\n"
        "\n"
        "// @param tilt_2 0 0 0   \n"
        "int tool_descend(void);\n",
        kPath);
    EXPECT_EQ(h.weight_mode, WeightMode::kStrength);
    ASSERT_EQ(h.params.size(), 3u);
    EXPECT_EQ(h.params[0].name, "falloff");
    EXPECT_EQ(h.params[0].min, 0.0f);
    EXPECT_EQ(h.params[0].max, 1.0f);
    EXPECT_EQ(h.params[0].default_value, 0.5f);
    EXPECT_EQ(h.params[0].description, "how soft the edge is");
    EXPECT_EQ(h.params[1].name, "reach");
    EXPECT_EQ(h.params[1].min, -2.5f);
    EXPECT_EQ(h.params[1].max, 40.0f);
    EXPECT_EQ(h.params[1].default_value, -2.5f);
    EXPECT_EQ(h.params[1].description, "");
    EXPECT_EQ(h.params[2].name, "tilt_2");  // min == max is a fixed parameter, allowed
    EXPECT_EQ(h.params[2].description, "");
}

TEST(ToolHeader, WithoutDeclarationsTheWeightScalesTheTip) {
    const ToolHeader h = parse_tool_header("/* no header */\nint tool_descend(void);\n", kPath);
    EXPECT_EQ(h.weight_mode, WeightMode::kScalesTip);
    EXPECT_TRUE(h.params.empty());
    EXPECT_EQ(parse_tool_header("// @weight scales-tip\n", kPath).weight_mode, WeightMode::kScalesTip);
    EXPECT_EQ(parse_tool_header("", kPath).params.size(), 0u);
}

TEST(ToolHeader, TheHeaderEndsAtTheFirstLineOfCode) {
    // After the first line that is neither blank nor a // comment, @ lines are ordinary comments.
    const ToolHeader h = parse_tool_header(
        "// @weight strength\n"
        "/* the header ends here */\n"
        "// @param late 0 1 0.5\n"
        "// @frobnicate\n"
        "int x; // @weight scales-tip\n",
        kPath);
    EXPECT_EQ(h.weight_mode, WeightMode::kStrength);
    EXPECT_TRUE(h.params.empty());
}

TEST(ToolHeader, ErrorsNameTheFileAndTheLine) {
    EXPECT_EQ(header_error("// @weight strength\n\n// @param falloff 0 one 0.5\n"),
              "kernels/tools/x.cl line 3: @param falloff: the maximum \"one\" is not a number");
    EXPECT_EQ(header_error("// @param falloff 0 1 0.5x\n"),
              "kernels/tools/x.cl line 1: @param falloff: the default \"0.5x\" is not a number");
    EXPECT_EQ(
        header_error("// @param falloff 0 1\n"),
        "kernels/tools/x.cl line 1: @param falloff has no default (write: @param NAME MIN MAX DEFAULT)");
    EXPECT_EQ(header_error("// @param falloff 0 1e39 0\n"),
              "kernels/tools/x.cl line 1: @param falloff: the maximum \"1e39\" is not a finite float");
    EXPECT_EQ(header_error("// @param falloff nan 1 0\n"),
              "kernels/tools/x.cl line 1: @param falloff: the minimum \"nan\" is not a finite float");
    EXPECT_EQ(header_error("// @param falloff 2 1 1.5\n"),
              "kernels/tools/x.cl line 1: @param falloff: the minimum 2 is above the maximum 1");
    EXPECT_EQ(header_error("// @param falloff 0 1 1.5\n"),
              "kernels/tools/x.cl line 1: @param falloff: the default 1.5 is outside 0..1");
    EXPECT_EQ(header_error("// @param a 0 1 0\n// @param a 0 2 0\n"),
              "kernels/tools/x.cl line 2: @param a is declared twice");
    EXPECT_EQ(header_error("// @param a 0 1 0\n// @param b 0 1 0\n// @param c 0 1 0\n"
                           "// @param d 0 1 0\n// @param e 0 1 0\n"),
              "kernels/tools/x.cl line 5: @param e: a tool has at most 4 parameters (pv_stroke::params)");
    EXPECT_EQ(
        header_error("// @weigth strength\n"),
        "kernels/tools/x.cl line 1: unknown declaration @weigth (a tool's header knows @weight and @param)");
    EXPECT_EQ(header_error("// @weight heavy\n"),
              "kernels/tools/x.cl line 1: @weight must be \"strength\" or \"scales-tip\", not \"heavy\"");
    EXPECT_EQ(header_error("// @weight strength\n// @weight strength\n"),
              "kernels/tools/x.cl line 2: @weight is declared twice");
    EXPECT_EQ(header_error("// @param Fall 0 1 0\n"),
              "kernels/tools/x.cl line 1: @param \"Fall\": a parameter's name is a-z, 0-9 and _, not "
              "starting with a digit");
    EXPECT_EQ(
        header_error("// @param\n"),
        "kernels/tools/x.cl line 1: @param has no name (write: @param NAME MIN MAX DEFAULT [description])");
}

ToolInfo two_params() {
    ToolInfo t;
    t.name = "x";
    t.path = kPath;
    t.params = parse_tool_header("// @param falloff 0 1 0.5\n// @param reach -1 3 2\n", kPath).params;
    return t;
}

TEST(ToolHeader, DefaultsFillTheDeclaredSlotsAndZeroTheRest) {
    pv_stroke s{};
    for (float& p : s.params) p = 7.0f;
    apply_param_defaults(two_params(), s);
    EXPECT_EQ(s.params[0], 0.5f);
    EXPECT_EQ(s.params[1], 2.0f);
    EXPECT_EQ(s.params[2], 0.0f);
    EXPECT_EQ(s.params[3], 0.0f);
}

TEST(ToolHeader, SetParamChecksTheNameAndTheRange) {
    const ToolInfo t = two_params();
    pv_stroke s{};
    set_param(t, s, "reach", -1.0f);
    set_param(t, s, "falloff", 1.0f);
    EXPECT_EQ(s.params[0], 1.0f);
    EXPECT_EQ(s.params[1], -1.0f);
    EXPECT_EQ(param_index(t, "reach"), 1);
    EXPECT_EQ(param_index(t, "nope"), -1);
    const auto error = [&](const std::string& name, float value) {
        try {
            set_param(t, s, name, value);
        } catch (const StrokeError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("reach", 3.5f), "tool \"x\" parameter \"reach\" must be -1..3, not 3.5");
    EXPECT_EQ(error("reach", std::numeric_limits<float>::quiet_NaN()),
              "tool \"x\" parameter \"reach\" must be -1..3, not nan");
    EXPECT_EQ(error("fallof", 0.5f),
              "tool \"x\" has no parameter \"fallof\" (its parameters: falloff, reach)");
    ToolInfo bare;
    bare.name = "add";
    EXPECT_EQ(
        [&] {
            try {
                set_param(bare, s, "falloff", 0.5f);
            } catch (const StrokeError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        }(),
        "tool \"add\" has no parameter \"falloff\" (it has none)");
    EXPECT_EQ(s.params[1], -1.0f);  // refused values change nothing
}

}  // namespace
}  // namespace pv
