// `polyvox` with neither a headset nor a display runs the headless demo: it replays the demo
// painting and writes demo.png, which shows the painting (not a blank image).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "polyvox/gl/png_writer.h"

namespace {

namespace fs = std::filesystem;

TEST(HeadlessDemo, WritesAPngOfThePainting) {
    const fs::path dir = fs::temp_directory_path() / ("polyvox_demo_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string command = "cd '" + dir.string() +
                                "' && env -u DISPLAY -u WAYLAND_DISPLAY XR_RUNTIME_JSON=" + dir.string() +
                                "/no-runtime.json '" + POLYVOX_BINARY + "' > demo.log 2>&1";
    const int rc = std::system(command.c_str());
    ASSERT_EQ(rc, 0) << "polyvox failed; see " << dir << "/demo.log";
    ASSERT_TRUE(fs::exists(dir / "demo.png"));
    const pv::gl::PngImage png = pv::gl::read_png_rgba8((dir / "demo.png").string());
    ASSERT_GT(png.width, 0);
    std::map<uint32_t, size_t> colours;
    for (size_t p = 0; p + 3 < png.rgba.size(); p += 4)
        colours[uint32_t(png.rgba[p]) | uint32_t(png.rgba[p + 1]) << 8 | uint32_t(png.rgba[p + 2]) << 16]++;
    size_t background = 0;
    for (const auto& [colour, count] : colours) background = std::max(background, count);
    const double painted = 1.0 - double(background) / double(png.width * png.height);
    EXPECT_GT(painted, 0.15) << "the demo image is mostly one colour";
    EXPECT_GT(colours.size(), 50u) << "a shaded painting has many colours";
    fs::remove_all(dir);
}

}  // namespace
