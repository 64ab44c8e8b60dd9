// cli_numbers.cpp — see cli_numbers.h.
#include "cli_numbers.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "polyvox/core/json_input.h"

namespace pv::app {
namespace {

[[noreturn]] void fail(const char* option, const std::string& what) {
    throw std::invalid_argument(std::string(option) + ": " + what);
}

std::string range_text(double lo, double hi) {
    return ">= " + format_number(lo) + " and <= " + format_number(hi);
}

// `what`'s value in [lo, hi] (finite), else "OPTION: the WHAT must be a number ..., not V".
float checked(double v, const char* option, const std::string& what, double lo, double hi,
              bool lo_open = false, const std::string& unit = "") {
    if (!std::isfinite(v) || (lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi))
        fail(option, what + " must be a number " +
                         (lo_open ? "> " + format_number(lo) : ">= " + format_number(lo)) +
                         " and <= " + format_number(hi) + unit + ", not " + format_number(v));
    return static_cast<float>(v);
}

}  // namespace

std::vector<double> parse_doubles(const std::string& text, const char* what) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = item.empty() ? 0.0 : std::strtod(item.c_str(), &end);
        if (item.empty() || end != item.c_str() + item.size())
            fail(what, "\"" + printable(item, 40) + "\" is not a number");
        out.push_back(v);
    }
    // getline drops a last empty item: "1,2," is two numbers and a missing one.
    if (!text.empty() && text.back() == ',') fail(what, "\"\" is not a number");
    return out;
}

std::vector<float> parse_numbers(const std::string& text, const char* what) {
    std::vector<float> out;
    for (const double v : parse_doubles(text, what)) {
        if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max()))
            fail(what, format_number(v) + " is beyond the range of a float");
        out.push_back(static_cast<float>(v));
    }
    return out;
}

double check_number(double value, const char* option, double lo, double hi) {
    if (!std::isfinite(value) || !(value >= lo) || !(value <= hi))
        fail(option, "must be a number " + range_text(lo, hi) + ", not " + format_number(value));
    return value;
}

std::string positive_number_problem(const std::string& text) {
    char* end = nullptr;
    const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
        return "must be a number > 0, not \"" + printable(text, 40) + "\"";
    if (!std::isfinite(v) || !(v > 0.0)) return "must be a number > 0, not " + format_number(v);
    return "";
}

int check_integer(int value, const char* option, int lo, int hi) {
    if (value < lo || value > hi)
        fail(option, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                         ", not " + std::to_string(value));
    return value;
}

ImageSize parse_image_size(const std::string& text, const char* option, int eyes) {
    const auto malformed = [&] {
        fail(option, "must be WxH (e.g. 960x540), not \"" + printable(text, 40) + "\"");
    };
    const size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size()) malformed();
    // Digits only, so "64x48abc", "+5x5" and " 5x5" are refused; the values may be any size.
    uint64_t w = 0, h = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    const auto [w_end, w_error] = std::from_chars(begin, begin + x, w);
    const auto [h_end, h_error] = std::from_chars(begin + x + 1, end, h);
    if (w_end != begin + x || h_end != end) malformed();
    const bool too_big =
        w_error == std::errc::result_out_of_range || h_error == std::errc::result_out_of_range;
    if (too_big || w < 1 || h < 1 || w > uint64_t(kMaxImageSide) || h > uint64_t(kMaxImageSide))
        fail(option, "the width and height must be 1 to " + std::to_string(kMaxImageSide) + ", not " +
                         printable(text, 40));
    const int64_t pixels = int64_t(w) * int64_t(h) * eyes;
    if (pixels > kMaxImagePixels)
        fail(option, text + (eyes > 1 ? " with --stereo" : "") + " is " + std::to_string(pixels) +
                         " pixels; at most " + std::to_string(kMaxImagePixels));
    return {int(w), int(h)};
}

CameraValue parse_camera(const std::string& text, const char* option) {
    const std::vector<double> c = parse_doubles(text, option);
    if (c.size() != 6 && c.size() != 7)
        fail(option,
             "needs 6 or 7 numbers, EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES], not " + std::to_string(c.size()));
    static const char* names[6] = {"the eye's x",    "the eye's y",    "the eye's z",
                                   "the target's x", "the target's y", "the target's z"};
    for (int i = 0; i < 6; ++i)
        checked(c[size_t(i)], option, names[i], -kMaxCameraCoordinate, kMaxCameraCoordinate);
    // In double, before the floats: at a million metres a float's step is 6 cm.
    const double dx = c[3] - c[0], dy = c[4] - c[1], dz = c[5] - c[2];
    const double largest = std::max(
        {std::abs(c[0]), std::abs(c[1]), std::abs(c[2]), std::abs(c[3]), std::abs(c[4]), std::abs(c[5])});
    const double least = std::max(1e-3, 1e-5 * largest);
    if (std::sqrt(dx * dx + dy * dy + dz * dz) < least)
        fail(option, "the eye and the target are the same point (they must be at least " +
                         format_number(least) + " m apart)");
    CameraValue v;
    v.eye = {float(c[0]), float(c[1]), float(c[2])};
    v.target = {float(c[3]), float(c[4]), float(c[5])};
    if (c.size() == 7)
        v.fovy = glm::radians(
            checked(c[6], option, "the field of view", kMinFovDegrees, kMaxFovDegrees, false, " degrees"));
    return v;
}

BrushValue parse_brush(const std::string& text, const char* option) {
    const std::vector<double> b = parse_doubles(text, option);
    if (b.size() != 4 && b.size() != 7)
        fail(option, "needs 4 or 7 numbers, X,Y,Z,DIAMETER[,R,G,B], not " + std::to_string(b.size()));
    BrushValue v;
    static const char* axes[3] = {"the position's x", "the position's y", "the position's z"};
    for (int i = 0; i < 3; ++i)
        v.position[i] = checked(b[size_t(i)], option, axes[i], -kMaxBrushCoordinate, kMaxBrushCoordinate);
    v.diameter = checked(b[3], option, "the diameter", 0.0, kMaxBrushDiameter, true);
    if (b.size() == 7) {
        static const char* channels[3] = {"the colour's red", "the colour's green", "the colour's blue"};
        glm::vec3 colour;
        for (int i = 0; i < 3; ++i) colour[i] = checked(b[size_t(4 + i)], option, channels[i], 0.0, 1.0);
        v.colour = colour;
    }
    return v;
}

int timeline_frames(double duration_s, double fps) {
    const double frames = std::floor(duration_s * fps) + 1.0;
    if (!(frames >= 1.0 && frames <= double(kMaxReplayFrames) + 1.0))
        throw std::invalid_argument("the timeline is " + format_number(duration_s) +
                                    " s long: " + format_number(frames) + " frames at " + format_number(fps) +
                                    " fps; at most " + std::to_string(kMaxReplayFrames));
    return static_cast<int>(frames);
}

}  // namespace pv::app
