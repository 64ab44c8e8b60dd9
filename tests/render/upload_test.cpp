// The data path: the GL copy of the Data Buffer receives exactly the ranges the Voxel State
// reports as changed, everything after creation or a change of capacity, and equals the
// OpenCL buffer afterwards.
#include <cstring>

#include "render_fixture.h"

namespace pv::render::test {
namespace {

std::vector<pv_node> gl_nodes(GLuint buffer, uint32_t first, uint32_t count) {
    std::vector<pv_node> nodes(count);
    glGetNamedBufferSubData(buffer, GLintptr(size_t(first) * sizeof(pv_node)),
                            GLsizeiptr(count * sizeof(pv_node)), nodes.data());
    return nodes;
}

bool same(const pv_node& a, const pv_node& b) { return std::memcmp(&a, &b, sizeof(pv_node)) == 0; }

TEST_F(RenderTest, UploadsEverythingFirstThenOnlyChangedRanges) {
    const UploadStats first = renderer_->upload();
    EXPECT_TRUE(first.reallocated);
    EXPECT_EQ(first.bytes, uint64_t(state_->capacity()) * sizeof(pv_node));

    const UploadStats idle = renderer_->upload();
    EXPECT_FALSE(idle.reallocated);
    EXPECT_EQ(idle.bytes, 0u);
    EXPECT_EQ(idle.ranges, 0u);

    // Three nodes written behind the Voxel State's back, then reported: only they travel.
    pv_node written[3] = {};
    for (int k = 0; k < 3; ++k) {
        written[k].meta = PV_META_SOLID;
        written[k].attr[PV_ATTR_COLOUR] = 0x11223344u + uint32_t(k);
        for (uint32_t& c : written[k].child) c = PV_NONE;
    }
    const uint32_t at = 1000;
    state_->runtime().write(state_->data_buffer(), at * sizeof(pv_node), sizeof written, written);
    state_->mark_changed({at, 3});
    const UploadStats small = renderer_->upload();
    EXPECT_EQ(small.ranges, 1u);
    EXPECT_EQ(small.bytes, 3 * sizeof(pv_node));
    const std::vector<pv_node> copy = gl_nodes(renderer_->mirror().buffer(), at, 3);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(copy[size_t(k)], written[k])) << "node " << at + k;
}

TEST_F(RenderTest, CopyEqualsTheDataBufferAfterStrokes) {
    scene("sphere");
    renderer_->upload();
    ToolExecuter& ex = *executer_;
    const SvoId svo = state_->svos().front();
    ex.apply(svo, "paint", make_stroke(40, 64, 64, 90, 64, 64, 30));
    const UploadStats after = renderer_->upload();
    EXPECT_GT(after.bytes, 0u);
    const VoxelStateSnapshot snap = state_->snapshot();
    const std::vector<pv_node> copy = gl_nodes(renderer_->mirror().buffer(), 0, state_->capacity());
    size_t differ = 0;
    for (size_t i = 0; i < copy.size(); ++i) differ += !same(copy[i], snap.nodes[i]);
    EXPECT_EQ(differ, 0u);
}

TEST_F(RenderTest, NewCapacityReallocatesAndUploadsEverything) {
    NodeMirror mirror;
    EXPECT_TRUE(mirror.sync(*state_).reallocated);
    EXPECT_FALSE(mirror.sync(*state_).reallocated);
    // A Data Buffer of another capacity (as after the Memory Manager grows it).
    VoxelState bigger(pv::test::runtime(), {.capacity_nodes = 1u << 19, .max_svos = 8});
    const UploadStats grown = mirror.sync(bigger);
    EXPECT_TRUE(grown.reallocated);
    EXPECT_EQ(grown.bytes, uint64_t(1u << 19) * sizeof(pv_node));
    EXPECT_EQ(mirror.capacity(), 1u << 19);
    GLint64 size = 0;
    glGetNamedBufferParameteri64v(mirror.buffer(), GL_BUFFER_SIZE, &size);
    EXPECT_EQ(size, GLint64(1u << 19) * GLint64(sizeof(pv_node)));
}

TEST_F(RenderTest, DefaultCapacitySpansSeveralShaderStorageBlocksWhenNeeded) {
    // The default Data Buffer (192 MiB) is larger than llvmpipe's 128 MiB block limit: the copy is
    // bound as several ranges and the trace reads across them.
    GLint64 max_block = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_block);
    VoxelState big(pv::test::runtime(), {.capacity_nodes = kDefaultCapacityNodes, .max_svos = 4});
    ToolExecuter ex(big);
    const Scene s = build_builtin_scene("sphere", big, ex);
    Renderer renderer(big);
    renderer.upload();
    const int expected_chunks = int(
        (uint64_t(kDefaultCapacityNodes) * sizeof(pv_node) + uint64_t(max_block) - 1) / uint64_t(max_block));
    EXPECT_EQ(renderer.mirror().chunks(), std::max(expected_chunks, 1));
    const View view = look_at(s.eye, s.target, s.fovy, 48, 32);
    gl::OffscreenTarget target(48, 32);
    target.bind();
    renderer.draw(view, bare_frame(s));
    const std::vector<uint8_t> rgba = target.read_rgba();
    const ReferenceImage ref = render_reference(big.snapshot(), big, bare_frame(s), view);
    size_t agree = 0;
    for (size_t p = 0; p < ref.rgba.size(); ++p) agree += (rgba[p * 4 + 3] >= 128) == (ref.rgba[p].a >= 0.5f);
    EXPECT_GE(double(agree) / double(ref.rgba.size()), 0.995);
    EXPECT_GT(ref.hit_rays, 100u);
}

TEST(DataPath, ChoiceSaysWhy) {
    cl::DeviceInfo pocl;
    pocl.device_name = "pthread-cpu";
    const DataPathChoice copy = choose_data_path(pocl);
    EXPECT_EQ(copy.path, DataPath::kCopyChangedRanges);
    EXPECT_NE(copy.reason.find("does not offer cl_khr_gl_sharing"), std::string::npos) << copy.reason;
    cl::DeviceInfo gpu;
    gpu.device_name = "gpu";
    gpu.gl_sharing = true;
    EXPECT_EQ(choose_data_path(gpu, false).path, DataPath::kCopyChangedRanges);
    EXPECT_NE(choose_data_path(gpu, false).reason.find("not created against"), std::string::npos);
    EXPECT_EQ(choose_data_path(gpu, true).path, DataPath::kSharedBuffer);
}

}  // namespace
}  // namespace pv::render::test
