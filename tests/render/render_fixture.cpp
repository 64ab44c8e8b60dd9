#include "render_fixture.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "polyvox/gl/png_writer.h"

namespace pv::render::test {

std::string Comparison::summary() const {
    std::ostringstream s;
    s << "coverage agrees on " << coverage_agree << "/" << pixels << " (" << 100.0 * coverage_fraction()
      << " %), gpu covered " << gpu_covered << ", reference covered " << ref_covered << "; colour close on "
      << colour_close << "/" << both_covered << " (" << 100.0 * colour_fraction() << " %), mean error "
      << mean_colour_error << "; depth close on " << depth_close << "/" << depth_compared;
    return s.str();
}

float view_distance(const glm::mat4& p, float window_depth) {
    const float ndc = 2.0f * window_depth - 1.0f;
    return p[3][2] / (ndc + p[2][2]);
}

Comparison compare(const GpuImage& gpu, const ReferenceImage& ref, const View& view, float colour_tolerance,
                   float depth_tolerance) {
    Comparison c;
    c.pixels = size_t(gpu.width) * size_t(gpu.height);
    double error_sum = 0.0;
    for (size_t p = 0; p < c.pixels; ++p) {
        const float ga = gpu.rgba[p * 4 + 3] / 255.0f, ra = ref.rgba[p].a;
        const bool gc = ga >= 0.5f, rc = ra >= 0.5f;
        c.gpu_covered += gc;
        c.ref_covered += rc;
        c.coverage_agree += gc == rc;
        if (!(gc && rc)) continue;
        ++c.both_covered;
        float worst = 0.0f;
        for (int k = 0; k < 4; ++k) {
            const float e = std::fabs(gpu.rgba[p * 4 + size_t(k)] / 255.0f - ref.rgba[p][k]);
            worst = std::max(worst, e);
            error_sum += e / 4.0;
        }
        c.colour_close += worst <= colour_tolerance;
        if (gpu.depth[p] < 1.0f && ref.depth[p] < 1.0f) {
            ++c.depth_compared;
            const float dz = std::fabs(view_distance(view.projection, gpu.depth[p]) -
                                       view_distance(view.projection, ref.depth[p]));
            c.depth_close += dz <= depth_tolerance;
        }
    }
    c.mean_colour_error = c.both_covered ? error_sum / double(c.both_covered) : 0.0;
    return c;
}

void RenderTest::SetUp() {
    gl_ = std::make_unique<gl::HeadlessGl>();
    // 2^18 nodes (12 MiB) keeps the first upload and the reference's snapshot quick.
    state_ = std::make_unique<VoxelState>(pv::test::runtime(),
                                          VoxelStateDesc{.capacity_nodes = 1u << 18, .max_svos = 8});
    executer_ = std::make_unique<ToolExecuter>(*state_);
    renderer_ = std::make_unique<Renderer>(*state_);
}

void RenderTest::TearDown() {
    renderer_.reset();
    executer_.reset();
    state_.reset();
    gl_.reset();
}

GpuImage RenderTest::render(const FrameDesc& frame, const View& view) {
    gl::OffscreenTarget target(view.width, view.height);
    target.bind();
    renderer_->upload();
    renderer_->draw(view, frame);
    renderer_->end_frame();
    return {view.width, view.height, target.read_rgba(), target.read_depth()};
}

ReferenceImage RenderTest::reference(const FrameDesc& frame, const View& view) {
    return render_reference(state_->snapshot(), *state_, frame, view);
}

void RenderTest::save_on_failure(const std::string& name, const GpuImage& gpu, const ReferenceImage& ref) {
    // PV_SAVE_RENDERS=1 writes them for passing tests too.
    if (!HasFailure() && std::getenv("PV_SAVE_RENDERS") == nullptr) return;
    std::vector<uint8_t> bytes(ref.rgba.size() * 4);
    for (size_t p = 0; p < ref.rgba.size(); ++p)
        for (int k = 0; k < 4; ++k)
            bytes[p * 4 + size_t(k)] = uint8_t(std::lround(std::clamp(ref.rgba[p][k], 0.0f, 1.0f) * 255.0f));
    // Next to the test binary, so a run from the source tree leaves nothing in it.
    const std::string base =
        std::filesystem::read_symlink("/proc/self/exe").parent_path().string() + "/" + name;
    gl::write_png_rgba8(base + "_gpu.png", gpu.width, gpu.height, gpu.rgba, true);
    gl::write_png_rgba8(base + "_reference.png", ref.width, ref.height, bytes, true);
    std::cerr << "wrote " << base << "_gpu.png and " << base << "_reference.png\n";
}

FrameDesc bare_frame(const Scene& scene) {
    FrameDesc f;
    f.svos = scene.svos;
    f.grid = false;
    f.background = glm::vec4(0.0f);
    return f;
}

}  // namespace pv::render::test
