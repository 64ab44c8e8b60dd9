// cli_numbers.h — number values on the command line ("1.5,2,-3", "960x540", --fps, --frames),
// checked before any work starts: finite, in the documented range, with errors that name the
// option, state the range and show the value as given (docs/replay.md, docs/renderer.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pv::app {

// The documented limits.
inline constexpr double kMinFps = 0.01;  // frames per second of timeline time
inline constexpr double kMaxFps = 1000.0;
inline constexpr int kMaxReplayFrames = 3'600'000;            // an hour at the highest rate
inline constexpr int kMaxImageSide = 16384;                   // pixels, each of W and H
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 25;  // W x H (x 2 eyes): 128 MiB of RGBA
inline constexpr double kMaxCameraCoordinate = 1e6;           // metres
inline constexpr double kMinFovDegrees = 0.1, kMaxFovDegrees = 179.0;
inline constexpr double kMaxBrushCoordinate = 1e4;  // metres
inline constexpr double kMaxBrushDiameter = 10.0;

// Comma-separated numbers; throws std::invalid_argument naming `what` and the bad item. A value
// beyond a float's range is refused too (it would become infinite).
std::vector<float> parse_numbers(const std::string& text, const char* what);
// The same as doubles, unchecked beyond being numbers ("nan" and "inf" are numbers here).
std::vector<double> parse_doubles(const std::string& text, const char* what);

// `value` unless it is not finite or outside [lo, hi]: "OPTION: must be a number >= lo and <= hi, not V".
double check_number(double value, const char* option, double lo, double hi);
// For CLI11's check() on a size or a factor: "" when `text` is a finite number > 0, else what is
// wrong ("must be a number > 0, not 0"); CLI11 puts the option's name in front.
std::string positive_number_problem(const std::string& text);
int check_integer(int value, const char* option, int lo, int hi);

struct ImageSize {
    int width = 0, height = 0;
};
// "WxH", each 1..kMaxImageSide, W x H x `eyes` at most kMaxImagePixels.
ImageSize parse_image_size(const std::string& text, const char* option, int eyes = 1);

struct CameraValue {
    glm::vec3 eye{0.0f}, target{0.0f};
    std::optional<float> fovy;  // radians, when given
};
// "EX,EY,EZ,TX,TY,TZ[,FOV_DEGREES]": coordinates within ±kMaxCameraCoordinate, the eye apart from
// the target, the field of view within [kMinFovDegrees, kMaxFovDegrees]. (Looking straight up or
// down is fine: render::look_at picks another up vector.)
CameraValue parse_camera(const std::string& text, const char* option);

struct BrushValue {
    glm::vec3 position{0.0f};
    float diameter = 0.0f;
    std::optional<glm::vec3> colour;
};
// "X,Y,Z,DIAMETER[,R,G,B]": a position within ±kMaxBrushCoordinate, a diameter in
// (0, kMaxBrushDiameter], colours 0..1.
BrushValue parse_brush(const std::string& text, const char* option);

// The frames a timeline of `duration_s` takes at `fps`: one at t = 0, then one every 1/fps up to
// the end. Computed in double and checked (at most kMaxReplayFrames + 1), so it never overflows.
int timeline_frames(double duration_s, double fps);

}  // namespace pv::app
