// cli_numbers_test.cpp — command-line number values (src/app/cli_numbers.cpp): --size, --camera,
// --brush, --fps, --frames and the timeline frame count, each refused with the option's name,
// the range and the value, and never an overflow.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cli_numbers.h"

namespace pv::app {
namespace {

template <typename F>
std::string error_of(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}

TEST(CliNumbers, ImageSizes) {
    EXPECT_EQ(parse_image_size("960x540", "--size").width, 960);
    EXPECT_EQ(parse_image_size("960x540", "--size").height, 540);
    EXPECT_EQ(error_of([] { parse_image_size("0x0", "--size"); }),
              "--size: the width and height must be 1 to 16384, not 0x0");
    EXPECT_EQ(error_of([] { parse_image_size("99999999999999999999x1", "--size"); }),
              "--size: the width and height must be 1 to 16384, not 99999999999999999999x1");
    EXPECT_EQ(error_of([] { parse_image_size("64x48abc", "--size"); }),
              "--size: must be WxH (e.g. 960x540), not \"64x48abc\"");
    EXPECT_EQ(error_of([] { parse_image_size("-64x48", "--size"); }),
              "--size: must be WxH (e.g. 960x540), not \"-64x48\"");
    EXPECT_EQ(error_of([] { parse_image_size("64x", "--size"); }),
              "--size: must be WxH (e.g. 960x540), not \"64x\"");
    EXPECT_EQ(error_of([] { parse_image_size("16384x16384", "--size"); }),
              "--size: 16384x16384 is 268435456 pixels; at most 33554432");
    EXPECT_EQ(error_of([] { parse_image_size("8192x4096", "--size", 2); }),
              "--size: 8192x4096 with --stereo is 67108864 pixels; at most 33554432");
}

TEST(CliNumbers, Cameras) {
    const CameraValue c = parse_camera("0,1.5,3,0,1,0,45", "--camera");
    EXPECT_FLOAT_EQ(c.eye.y, 1.5f);
    EXPECT_NEAR(*c.fovy, 0.785398f, 1e-5f);
    EXPECT_FALSE(parse_camera("0,5,0,0,0,0", "--camera").fovy)
        << "straight down is fine: look_at picks another up";
    EXPECT_EQ(error_of([] { parse_camera("nan,1,2,0,1,0", "--camera"); }),
              "--camera: the eye's x must be a number >= -1e6 and <= 1e6, not nan");
    EXPECT_EQ(error_of([] { parse_camera("0,1,2,0,inf,0", "--camera"); }),
              "--camera: the target's y must be a number >= -1e6 and <= 1e6, not inf");
    EXPECT_EQ(error_of([] { parse_camera("1e39,1,2,0,1,0", "--camera"); }),
              "--camera: the eye's x must be a number >= -1e6 and <= 1e6, not 1e39");
    EXPECT_EQ(error_of([] { parse_camera("1,1,1,1,1,1", "--camera"); }),
              "--camera: the eye and the target are the same point (they must be at least 0.001 m apart)");
    EXPECT_EQ(error_of([] { parse_camera("0,1,3,0,1,0,0", "--camera"); }),
              "--camera: the field of view must be a number >= 0.1 and <= 179 degrees, not 0");
    EXPECT_EQ(error_of([] { parse_camera("0,1,3,0,1,0,180", "--camera"); }),
              "--camera: the field of view must be a number >= 0.1 and <= 179 degrees, not 180");
    EXPECT_EQ(error_of([] { parse_camera("0,1,3,0,1", "--camera"); }),
              "--camera: needs 6 or 7 numbers, EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES], not 5");
    EXPECT_EQ(error_of([] { parse_camera("0,1,3,0,1,x", "--camera"); }), "--camera: \"x\" is not a number");
    EXPECT_EQ(error_of([] { parse_camera("0,1,3,0,1,0,", "--camera"); }), "--camera: \"\" is not a number");
}

TEST(CliNumbers, Brushes) {
    const BrushValue b = parse_brush("0,1,0,0.1,1,0.5,0", "--brush");
    EXPECT_FLOAT_EQ(b.diameter, 0.1f);
    EXPECT_FLOAT_EQ(b.colour->g, 0.5f);
    EXPECT_EQ(error_of([] { parse_brush("0,1,0,nan", "--brush"); }),
              "--brush: the diameter must be a number > 0 and <= 10, not nan");
    EXPECT_EQ(error_of([] { parse_brush("0,1,0,-1", "--brush"); }),
              "--brush: the diameter must be a number > 0 and <= 10, not -1");
    EXPECT_EQ(error_of([] { parse_brush("0,1,0,0.1,2,0,0", "--brush"); }),
              "--brush: the colour's red must be a number >= 0 and <= 1, not 2");
    EXPECT_EQ(error_of([] { parse_brush("0,1e30,0,0.1", "--brush"); }),
              "--brush: the position's y must be a number >= -10000 and <= 10000, not 1e30");
}

TEST(CliNumbers, RatesFramesAndTheFrameCount) {
    EXPECT_EQ(error_of([] { check_number(1e30, "--fps", kMinFps, kMaxFps); }),
              "--fps: must be a number >= 0.01 and <= 1000, not 1e30");
    EXPECT_EQ(error_of([] { check_number(std::nan(""), "--fps", kMinFps, kMaxFps); }),
              "--fps: must be a number >= 0.01 and <= 1000, not nan");
    EXPECT_EQ(error_of([] { check_integer(2000000000, "--frames", 0, kMaxReplayFrames); }),
              "--frames: must be an integer from 0 to 3600000, not 2000000000");
    EXPECT_EQ(timeline_frames(8.5, 20.0), 171);
    EXPECT_EQ(timeline_frames(0.0, 20.0), 1);
    EXPECT_EQ(timeline_frames(3600.0, kMaxFps), kMaxReplayFrames + 1);
    EXPECT_NE(error_of([] { timeline_frames(1e12, 20.0); }).find("at most 3600000"), std::string::npos);
    EXPECT_NE(error_of([] { timeline_frames(10.0, 1e30); }).find("at most 3600000"), std::string::npos);
}

// --scale and --voxel-size (CLI11's own PositiveNumber printed a range up to 1.8e308).
TEST(CliNumbers, PositiveNumbers) {
    EXPECT_EQ(positive_number_problem("0.004"), "");
    EXPECT_EQ(positive_number_problem("1e3"), "");
    EXPECT_EQ(positive_number_problem("0"), "must be a number > 0, not 0");
    EXPECT_EQ(positive_number_problem("-2"), "must be a number > 0, not -2");
    EXPECT_EQ(positive_number_problem("nan"), "must be a number > 0, not nan");
    EXPECT_EQ(positive_number_problem("inf"), "must be a number > 0, not inf");
    EXPECT_EQ(positive_number_problem("2 m"), "must be a number > 0, not \"2 m\"");
    EXPECT_EQ(positive_number_problem(""), "must be a number > 0, not \"\"");
}

TEST(CliNumbers, NumbersBeyondAFloatAreRefused) {
    EXPECT_EQ(error_of([] { parse_numbers("1,1e39", "--camera"); }),
              "--camera: 1e39 is beyond the range of a float");
    EXPECT_EQ(parse_numbers("1.5,-2", "--camera").at(1), -2.0f);
}

}  // namespace
}  // namespace pv::app
