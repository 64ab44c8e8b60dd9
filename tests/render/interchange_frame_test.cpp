// The whole frame, headless: input -> controls -> commands -> kernels -> upload -> render. A
// segment painted from this frame's input is visible in this frame's image.
#include <gtest/gtest.h>

#include "polyvox/gl/headless_gl.h"
#include "polyvox/gl/offscreen_target.h"
#include "polyvox/interchange/main_loop.h"
#include "polyvox/render/renderer.h"
#include "support/test_runtime.h"

namespace pv {
namespace {

constexpr int kW = 96, kH = 72;

struct Frame {
    gl::HeadlessGl gl;
    interchange::Engine engine{test::runtime(),
                               {.voxel_state = {.capacity_nodes = 1u << 18},
                                .memory = {},
                                .history_bytes = interchange::kDefaultHistoryBytes}};
    interchange::MainLoop loop{engine};
    render::Renderer renderer{engine.state()};
    gl::OffscreenTarget target{kW, kH};
    render::View view = render::look_at({0.3f, 1.0f, 1.0f}, {0.3f, 1.0f, 0.0f}, 0.8f, kW, kH);

    // Alpha-weighted "is anything painted" count of the image.
    size_t painted_pixels() {
        render::FrameDesc frame;
        frame.grid = false;
        for (const interchange::Layer& l : engine.layers())
            frame.svos.push_back({l.svo, l.position, l.orientation, l.voxel_size});
        target.bind();
        renderer.upload();
        renderer.draw(view, frame);
        renderer.end_frame();
        const std::vector<uint8_t> rgba = target.read_rgba();
        size_t n = 0;
        for (size_t p = 0; p < rgba.size(); p += 4)
            if (rgba[p] > 100 && rgba[p + 1] < 80) ++n;  // the brush is red; the background is dark grey
        return n;
    }
    input::InputFrame input(glm::vec3 tip, float trigger, int64_t t) const {
        input::InputFrame f;
        f.focused = true;
        f.time_ns = t;
        input::HandInput& h = f.hand(input::Hand::kRight);
        h.aim_valid = h.grip_valid = true;
        h.aim.position = h.grip.position = tip + glm::vec3(0, 0, loop.settings().tip_offset);
        h.trigger = trigger;
        return f;
    }
};

TEST(InterchangeFrame, ASegmentIsVisibleInTheFrameOfItsInput) {
    Frame f;
    ASSERT_TRUE(
        f.engine.run(interchange::CreateLayer{"canvas", {0, 0.7f, -0.3f}, {1, 0, 0, 0}, 0.005f, 7}).ok);
    interchange::Brush red;
    red.extent = glm::vec3(0.06f);
    red.colour = {0.9f, 0.1f, 0.1f, 1.0f};
    ASSERT_TRUE(f.engine.run(interchange::SetBrush{red}).ok);
    EXPECT_EQ(f.painted_pixels(), 0u);

    size_t previous = 0;
    int64_t t = 0;
    for (int frame = 0; frame < 6; ++frame, t += 11'000'000) {
        const glm::vec3 tip(0.15f + 0.06f * float(frame), 1.0f, 0.0f);
        const interchange::FrameReport report = f.loop.step(f.input(tip, 1.0f, t));
        EXPECT_TRUE(report.errors.empty()) << report.errors.front();
        EXPECT_GT(report.segments, 0u) << "frame " << frame;
        const size_t now = f.painted_pixels();
        EXPECT_GT(now, previous) << "frame " << frame << ": the new segment is not in this frame's image";
        previous = now;
    }
    PV_EXPECT_VALID(f.engine.state());
}

}  // namespace
}  // namespace pv
