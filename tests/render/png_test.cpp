#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/gl/png_writer.h"

namespace pv::render {
namespace {

std::filesystem::path temp_png(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("polyvox_test_" + name + ".png");
}

std::vector<uint8_t> gradient(int w, int h) {
    std::vector<uint8_t> rgba;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            rgba.insert(rgba.end(), {static_cast<uint8_t>(x * 40), static_cast<uint8_t>(y * 60),
                                     static_cast<uint8_t>(x + y), static_cast<uint8_t>(255 - x)});
        }
    }
    return rgba;
}

TEST(Png, RoundTripKeepsEveryByte) {
    const auto path = temp_png("round_trip");
    const std::vector<uint8_t> rgba = gradient(5, 3);
    gl::write_png_rgba8(path.string(), 5, 3, rgba, false);
    const gl::PngImage image = gl::read_png_rgba8(path.string());
    std::filesystem::remove(path);
    EXPECT_EQ(image.width, 5);
    EXPECT_EQ(image.height, 3);
    EXPECT_EQ(image.rgba, rgba);
}

TEST(Png, FlipYReversesRows) {
    const auto path = temp_png("flip");
    const std::vector<uint8_t> rgba = gradient(4, 3);
    gl::write_png_rgba8(path.string(), 4, 3, rgba, true);
    const gl::PngImage image = gl::read_png_rgba8(path.string());
    std::filesystem::remove(path);
    const size_t row = 4 * 4;
    for (size_t y = 0; y < 3; ++y) {
        const std::vector<uint8_t> got(image.rgba.begin() + static_cast<long>(y * row),
                                       image.rgba.begin() + static_cast<long>((y + 1) * row));
        const std::vector<uint8_t> want(rgba.begin() + static_cast<long>((2 - y) * row),
                                        rgba.begin() + static_cast<long>((3 - y) * row));
        EXPECT_EQ(got, want) << "row " << y;
    }
}

TEST(Png, ErrorsNameThePath) {
    const std::string bad = "/nonexistent/polyvox/out.png";
    try {
        gl::write_png_rgba8(bad, 1, 1, {1, 2, 3, 4}, false);
        FAIL() << "write to a missing directory did not throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
    try {
        (void)gl::read_png_rgba8(bad);
        FAIL() << "reading a missing file did not throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
}

TEST(Png, RejectsWrongBufferSize) {
    EXPECT_THROW(gl::write_png_rgba8(temp_png("bad_size").string(), 2, 2, {0, 0, 0, 0}, false),
                 std::runtime_error);
}

}  // namespace
}  // namespace pv::render
