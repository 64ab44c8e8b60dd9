// node_mirror.h — the renderer's GL copy of the Data Buffer (read by the trace as buffer
// textures) and of the Head Buffer (an SSBO) (design 4.2.5).
//
// Two data paths (docs/renderer.md). Shared: with cl_khr_gl_sharing the Data Buffer itself would
// be a GL buffer, acquired around kernels. Copy (what runs today, PoCL has no sharing): each frame
// copies to the GL buffer only the node ranges VoxelState::take_changed_ranges() reports, and
// everything once after the Data Buffer is created or its capacity changes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "polyvox/cl/cl_device.h"
#include "polyvox/gl/gl_handle.h"
#include "polyvox/voxel_state/voxel_state.h"

namespace pv::render {

enum class DataPath { kCopyChangedRanges, kSharedBuffer };

struct DataPathChoice {
    DataPath path = DataPath::kCopyChangedRanges;
    std::string reason;  // one sentence for `polyvox --info` and the log
};

// kSharedBuffer needs the device's cl_khr_gl_sharing and an OpenCL context created against the
// renderer's GL context, with the Data Buffer made by clCreateFromGLBuffer. `context_shared` says
// whether the runtime did that (today it never does; see docs/renderer.md).
DataPathChoice choose_data_path(const cl::DeviceInfo& device, bool context_shared = false);
const char* to_string(DataPath path);

struct UploadStats {
    uint32_t ranges = 0;       // ranges copied (reported ranges less than 64 nodes apart count as one)
    uint64_t bytes = 0;        // node bytes copied from OpenCL to GL
    bool reallocated = false;  // the GL buffer was (re)created: first sync or a new capacity
};

class NodeMirror {
public:
    // Needs a current GL 4.5 context. Texture ranges hold at most GL_MAX_TEXTURE_BUFFER_SIZE
    // texels, or `max_chunk_nodes` nodes when that is smaller and not 0 (tests use it to read
    // across several ranges without a large buffer).
    explicit NodeMirror(uint32_t max_chunk_nodes = 0);
    ~NodeMirror();
    NodeMirror(const NodeMirror&) = delete;
    NodeMirror& operator=(const NodeMirror&) = delete;

    // Brings the GL copy up to date with `state` (reads the changed ranges out of OpenCL).
    UploadStats sync(VoxelState& state);

    // Binds the node ranges to their texture units and the Head Buffer copy to its SSBO binding.
    void bind() const;
    // Called after the frame's draws: the next sync waits for them before overwriting.
    void fence();

    uint32_t capacity() const { return capacity_; }
    uint32_t chunk_nodes() const { return chunk_nodes_; }
    int chunks() const { return chunks_; }
    GLuint buffer() const { return nodes_.get(); }

private:
    void reallocate(uint32_t capacity);
    void copy(VoxelState& state, const std::vector<NodeRange>& ranges);

    gl::GlBuffer nodes_;
    std::vector<gl::GlTexture> node_textures_;  // one RGBA32UI buffer texture per range
    gl::GlBuffer heads_;
    uint32_t capacity_ = 0;
    uint32_t max_svos_ = 0;
    uint32_t chunk_nodes_ = 0;  // nodes per texture range
    uint32_t max_chunk_nodes_ = 0;
    int chunks_ = 0;
    GLsync fence_ = nullptr;
    std::vector<uint8_t> staging_;
    std::vector<uint32_t> head_copy_;
};

}  // namespace pv::render
