#include "polyvox/render/node_mirror.h"

#include <glad/gl.h>

#include <algorithm>

#include "polyvox/cl/cl_check.h"
#include "polyvox/gl/gl_check.h"
#include "polyvox/render/trace_constants.h"

namespace pv::render {
namespace {

// Large copies go through the staging buffer in pieces of this many nodes (12 MiB).
constexpr uint32_t kStagingNodes = 1u << 18;
// Ranges closer than this are copied as one: a few unchanged nodes cost less than a call each.
constexpr uint32_t kMergeGapNodes = 64;

std::vector<NodeRange> merge_close(const std::vector<NodeRange>& ranges) {
    std::vector<NodeRange> out;
    for (const NodeRange& r : ranges) {
        if (r.count == 0) continue;
        if (!out.empty() && r.first <= out.back().end() + kMergeGapNodes)
            out.back().count = std::max(out.back().end(), r.end()) - out.back().first;
        else
            out.push_back(r);
    }
    return out;
}

}  // namespace

DataPathChoice choose_data_path(const cl::DeviceInfo& device, bool context_shared) {
    if (!device.gl_sharing)
        return {DataPath::kCopyChangedRanges,
                device.device_name +
                    " does not offer cl_khr_gl_sharing, so each frame copies the changed node "
                    "ranges from OpenCL into the GL buffer"};
    if (!context_shared)
        return {DataPath::kCopyChangedRanges,
                device.device_name +
                    " offers cl_khr_gl_sharing, but the OpenCL context was not created against "
                    "the renderer's GL context, so each frame copies the changed node ranges"};
    return {DataPath::kSharedBuffer,
            device.device_name + " offers cl_khr_gl_sharing and the Data Buffer is a shared GL buffer"};
}

const char* to_string(DataPath path) {
    return path == DataPath::kSharedBuffer ? "shared GL buffer (cl_khr_gl_sharing)"
                                           : "copy of changed node ranges";
}

NodeMirror::NodeMirror(uint32_t max_chunk_nodes) {
    gl::require_gl45_core();
    GLint max_texels = 0, align = 1;
    PV_CHECK_GL(glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels));
    PV_CHECK_GL(glGetIntegerv(GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT, &align));
    // Each range starts at a multiple of the offset alignment: chunk_nodes * 48 must be one.
    uint64_t nodes = uint64_t(max_texels) / (sizeof(pv_node) / 16);
    if (max_chunk_nodes != 0) nodes = std::min<uint64_t>(nodes, max_chunk_nodes);
    nodes -= nodes % uint64_t(std::max(align, 1));
    if (nodes == 0) throw gl::GlError("GL_MAX_TEXTURE_BUFFER_SIZE is too small for the Data Buffer's nodes");
    max_chunk_nodes_ = uint32_t(std::min<uint64_t>(nodes, 1u << 30));
}

NodeMirror::~NodeMirror() {
    if (fence_ != nullptr) glDeleteSync(fence_);
}

void NodeMirror::reallocate(uint32_t capacity) {
    if (fence_ != nullptr) {
        glDeleteSync(fence_);
        fence_ = nullptr;
    }
    const uint64_t limit = uint64_t(max_chunk_nodes_) * PV_DATA_MAX_CHUNKS;
    if (capacity > limit)
        throw gl::GlError("the Data Buffer's " + std::to_string(capacity) + " nodes exceed the " +
                          std::to_string(limit) + " nodes that " + std::to_string(PV_DATA_MAX_CHUNKS) +
                          " buffer textures of GL_MAX_TEXTURE_BUFFER_SIZE texels can hold");
    chunks_ = int((uint64_t(capacity) + max_chunk_nodes_ - 1) / max_chunk_nodes_);
    chunk_nodes_ = chunks_ == 1 ? capacity : max_chunk_nodes_;
    node_textures_.clear();
    nodes_.reset();
    GLuint name = 0;
    PV_CHECK_GL(glCreateBuffers(1, &name));
    nodes_ = gl::GlBuffer(name);
    // Device-local storage, written only by glNamedBufferSubData: on a discrete GPU the shader
    // then reads video memory, not host memory over the bus.
    PV_CHECK_GL(glNamedBufferStorage(name, GLsizeiptr(uint64_t(capacity) * sizeof(pv_node)), nullptr,
                                     GL_DYNAMIC_STORAGE_BIT));
    capacity_ = capacity;
    // The trace reads the buffer through RGBA32UI buffer textures, one per range (nodes.glsl).
    for (int k = 0; k < chunks_; ++k) {
        const uint64_t first = uint64_t(k) * chunk_nodes_;
        const uint64_t count = std::min<uint64_t>(chunk_nodes_, capacity_ - first);
        GLuint texture = 0;
        PV_CHECK_GL(glCreateTextures(GL_TEXTURE_BUFFER, 1, &texture));
        node_textures_.emplace_back(texture);
        PV_CHECK_GL(glTextureBufferRange(texture, GL_RGBA32UI, name, GLintptr(first * sizeof(pv_node)),
                                         GLsizeiptr(count * sizeof(pv_node))));
    }
}

void NodeMirror::copy(VoxelState& state, const std::vector<NodeRange>& ranges) {
    // Batches of ranges fill the staging buffer with non-blocking reads and one clFinish, then go
    // to GL: one wait on OpenCL per batch, not per range.
    size_t r = 0, split = 0;  // `split`: nodes of ranges[r] already copied (a range longer than a batch)
    while (r < ranges.size()) {
        struct Piece {
            size_t staging, offset, bytes;
        };
        std::vector<Piece> pieces;
        size_t used = 0;
        while (r < ranges.size() && used < size_t(kStagingNodes) * sizeof(pv_node)) {
            const uint32_t end = std::min(ranges[r].end(), capacity_);
            const uint32_t first = ranges[r].first + uint32_t(split);
            const uint32_t room = kStagingNodes - uint32_t(used / sizeof(pv_node));
            const uint32_t n = first < end ? std::min(end - first, room) : 0;
            if (n > 0) pieces.push_back({used, size_t(first) * sizeof(pv_node), size_t(n) * sizeof(pv_node)});
            used += size_t(n) * sizeof(pv_node);
            if (first + n >= end) {
                ++r;
                split = 0;
            } else {
                split += n;
            }
        }
        staging_.resize(std::max(staging_.size(), used));
        for (const Piece& p : pieces)
            PV_CHECK_CL(clEnqueueReadBuffer(state.runtime().queue(), state.data_buffer(), CL_FALSE, p.offset,
                                            p.bytes, staging_.data() + p.staging, 0, nullptr, nullptr));
        state.runtime().finish();
        for (const Piece& p : pieces)
            PV_CHECK_GL(glNamedBufferSubData(nodes_.get(), GLintptr(p.offset), GLsizeiptr(p.bytes),
                                             staging_.data() + p.staging));
    }
}

UploadStats NodeMirror::sync(VoxelState& state) {
    UploadStats stats;
    // The previous frame's draws must be done reading before the buffer is overwritten (GL
    // orders glBufferSubData after them anyway; waiting here keeps drivers from shadow copies).
    if (fence_ != nullptr) {
        glClientWaitSync(fence_, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000);
        glDeleteSync(fence_);
        fence_ = nullptr;
    }
    std::vector<NodeRange> ranges = merge_close(state.take_changed_ranges());
    if (!nodes_ || state.capacity() != capacity_) {
        // A new GL buffer needs every node a tree can reach, and the Voxel State reports all of
        // them as changed since it was made, grown or restored; nodes still as heap_init left
        // them are free, no tree reaches them, and copying them (192 MiB by default) was most of
        // the first frame's time.
        reallocate(state.capacity());
        stats.reallocated = true;
    }
    for (const NodeRange& r : ranges) {
        if (r.first >= capacity_) continue;
        ++stats.ranges;
        stats.bytes += uint64_t(std::min(r.count, capacity_ - r.first)) * sizeof(pv_node);
    }
    copy(state, ranges);

    // The Head Buffer is max_svos words: cheaper to send whole than to track.
    head_copy_.assign(state.max_svos(), PV_NONE);
    for (SvoId svo : state.svos()) head_copy_.at(svo.slot) = state.root(svo);
    if (!heads_ || max_svos_ != state.max_svos()) {
        heads_.reset();
        GLuint name = 0;
        PV_CHECK_GL(glCreateBuffers(1, &name));
        heads_ = gl::GlBuffer(name);
        PV_CHECK_GL(
            glNamedBufferStorage(name, GLsizeiptr(head_copy_.size() * 4), nullptr, GL_DYNAMIC_STORAGE_BIT));
        max_svos_ = state.max_svos();
    }
    PV_CHECK_GL(glNamedBufferSubData(heads_.get(), 0, GLsizeiptr(head_copy_.size() * 4), head_copy_.data()));
    return stats;
}

void NodeMirror::bind() const {
    for (int k = 0; k < chunks_; ++k)
        PV_CHECK_GL(glBindTextureUnit(GLuint(PV_BINDING_NODES_0 + k), node_textures_[size_t(k)].get()));
    PV_CHECK_GL(glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PV_BINDING_HEADS, heads_.get()));
}

void NodeMirror::fence() {
    if (fence_ != nullptr) glDeleteSync(fence_);
    fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

}  // namespace pv::render
