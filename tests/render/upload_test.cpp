// The data path: the GL copy of the Data Buffer receives exactly the ranges the Voxel State
// reports as changed — nothing but the trees after creation (every other node is free),
// everything after a growth — and equals the OpenCL buffer on every node a tree reaches.
#include <algorithm>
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

// Every node reachable from a head of the snapshot (what the trace can read).
std::vector<bool> reachable(const VoxelStateSnapshot& s) {
    std::vector<bool> seen(s.nodes.size(), false);
    std::vector<uint32_t> stack;
    for (uint32_t head : s.heads)
        if (head != PV_NONE) stack.push_back(head);
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        if (seen[n]) continue;
        seen[n] = true;
        for (uint32_t c : s.nodes[n].child)
            if (c != PV_NONE) stack.push_back(c);
    }
    return seen;
}

TEST_F(RenderTest, UploadsOnlyTheTreesFirstThenOnlyChangedRanges) {
    // A fresh Voxel State is all free nodes: the first copy holds at most the roots, not the
    // whole buffer (192 MiB by default).
    const UploadStats first = renderer_->upload();
    EXPECT_TRUE(first.reallocated);
    EXPECT_LE(first.bytes, uint64_t(state_->max_svos()) * (1u << PV_DIRTY_PAGE_SHIFT) * sizeof(pv_node));
    EXPECT_LT(first.bytes, uint64_t(state_->capacity()) * sizeof(pv_node));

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
    const std::vector<bool> in_a_tree = reachable(snap);
    size_t differ = 0, compared = 0;
    for (size_t i = 0; i < copy.size(); ++i)
        if (in_a_tree[i]) {
            ++compared;
            differ += !same(copy[i], snap.nodes[i]);
        }
    EXPECT_GT(compared, 1000u);
    EXPECT_EQ(differ, 0u);
}

TEST_F(RenderTest, NewCapacityReallocatesAndUploadsEverything) {
    NodeMirror mirror;
    VoxelState bigger(pv::test::runtime(), {.capacity_nodes = 1u << 18, .max_svos = 8});
    EXPECT_TRUE(mirror.sync(bigger).reallocated);
    EXPECT_FALSE(mirror.sync(bigger).reallocated);
    // The Data Buffer grown, as the Memory Manager does.
    bigger.grow(1u << 19);
    const UploadStats grown = mirror.sync(bigger);
    EXPECT_TRUE(grown.reallocated);
    EXPECT_EQ(grown.bytes, uint64_t(1u << 19) * sizeof(pv_node));
    EXPECT_EQ(mirror.capacity(), 1u << 19);
    GLint64 size = 0;
    glGetNamedBufferParameteri64v(mirror.buffer(), GL_BUFFER_SIZE, &size);
    EXPECT_EQ(size, GLint64(1u << 19) * GLint64(sizeof(pv_node)));
}

TEST_F(RenderTest, TraceReadsAcrossSeveralTextureRanges) {
    // One buffer texture holds at most GL_MAX_TEXTURE_BUFFER_SIZE texels (2^27 on llvmpipe: the
    // default 192 MiB Data Buffer fits one); beyond that the copy is bound as several ranges.
    // Ranges of 2^16 nodes split this 2^18-node state into four, and the trace reads across them.
    const Scene s = scene("sphere");
    RendererOptions options;
    options.max_chunk_nodes = 1u << 16;
    Renderer renderer(*state_, options);
    renderer.upload();
    EXPECT_EQ(renderer.mirror().chunks(), 4);
    EXPECT_EQ(renderer.mirror().chunk_nodes(), 1u << 16);
    // The sphere's nodes lie in more than one range (heap sets hand out nodes across the buffer).
    const VoxelStateSnapshot snap = state_->snapshot();
    std::vector<bool> range_used(4, false);
    std::vector<uint32_t> stack{snap.heads.at(s.svos[0].svo.slot)};
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        range_used[n >> 16] = true;
        for (uint32_t c : snap.nodes[n].child)
            if (c != PV_NONE) stack.push_back(c);
    }
    EXPECT_GE(std::count(range_used.begin(), range_used.end(), true), 2);

    const View view = look_at(s.eye, s.target, s.fovy, 48, 32);
    gl::OffscreenTarget target(48, 32);
    target.bind();
    renderer.draw(view, bare_frame(s));
    renderer.end_frame();
    const std::vector<uint8_t> rgba = target.read_rgba();
    const ReferenceImage ref = render_reference(snap, *state_, bare_frame(s), view);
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
