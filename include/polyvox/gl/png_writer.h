#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pv::gl {

// Writes tightly packed 8-bit RGBA (w * h * 4 bytes). flip_y turns a bottom-up GL readback into a
// top-down image. Encoded in memory, then written atomically (core/files.h: a full disk leaves
// the old file, links are followed, the mode is kept). Throws std::runtime_error naming the path
// and what failed (libpng's message, or the system's).
void write_png_rgba8(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba, bool flip_y);

struct PngImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  // top-down, width * height * 4 bytes
};

// Reads any PNG libpng understands, converted to 8-bit RGBA. Throws like write_png_rgba8.
PngImage read_png_rgba8(const std::string& path);

}  // namespace pv::gl
