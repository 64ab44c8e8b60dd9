// png_output_test.cpp — write_png_rgba8 writes a whole PNG or none: a full disk (a file size
// limit, as `ulimit -f` sets) leaves the old file; a symlink is followed and kept; the mode is kept.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyvox/gl/png_writer.h"

namespace pv::render {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> noise(int w, int h) {
    std::vector<uint8_t> rgba(size_t(w) * size_t(h) * 4);
    uint32_t x = 12345;
    for (uint8_t& b : rgba) b = uint8_t((x = x * 1664525u + 1013904223u) >> 24);  // compresses badly
    return rgba;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class PngOutputTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("polyvox_png_output_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(PngOutputTest, FullDiskKeepsTheOldFile) {
    const fs::path p = dir_ / "shot.png";
    std::ofstream(p) << "old";
    struct rlimit old_limit {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    struct rlimit small = old_limit;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        gl::write_png_rgba8(p.string(), 64, 64, noise(64, 64), true);
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    EXPECT_NE(message.find(p.string() + ": writing failed: File too large"), std::string::npos) << message;
    EXPECT_EQ(read(p), "old");
}

TEST_F(PngOutputTest, LargeImagesAndLinksAndModes) {
    fs::create_directories(dir_ / "real");
    std::ofstream(dir_ / "real" / "shot.png") << "old";
    fs::permissions(dir_ / "real" / "shot.png", fs::perms::owner_read | fs::perms::owner_write);
    fs::create_symlink("real/shot.png", dir_ / "shot.png");
    // Noise does not compress: the encoder's first buffer is too small and it asks for more.
    const std::vector<uint8_t> rgba = noise(300, 200);
    gl::write_png_rgba8((dir_ / "shot.png").string(), 300, 200, rgba, false);
    EXPECT_TRUE(fs::is_symlink(dir_ / "shot.png"));
    EXPECT_EQ(fs::status(dir_ / "real" / "shot.png").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
    const gl::PngImage back = gl::read_png_rgba8((dir_ / "shot.png").string());
    EXPECT_EQ(back.width, 300);
    EXPECT_EQ(back.height, 200);
    EXPECT_EQ(back.rgba, rgba);
}

}  // namespace
}  // namespace pv::render
