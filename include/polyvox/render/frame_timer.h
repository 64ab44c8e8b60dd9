// frame_timer.h — the renderer's GPU time per frame, from GL_TIME_ELAPSED queries read back only
// once their results are in (a frame or two later), so measuring never makes the CPU wait.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "polyvox/gl/gl_handle.h"

namespace pv::render {

struct TimedFrame {
    double gpu_ms = 0.0;  // the GPU time of the work between begin() and end() in that frame
    float scale = 1.0f;   // the trace scale it was drawn at
};

class GpuFrameTimer {
public:
    GpuFrameTimer() = default;  // queries are made on first use, with the GL context current
    ~GpuFrameTimer();
    GpuFrameTimer(const GpuFrameTimer&) = delete;
    GpuFrameTimer& operator=(const GpuFrameTimer&) = delete;

    // Around each piece of the frame's work (each eye); pieces may not nest. A frame whose slot
    // is still waiting for results (more than kFrames in flight) is not timed.
    void begin();
    void end();
    // Closes the frame drawn at `scale`; returns the frames whose results came in, oldest first.
    std::vector<TimedFrame> end_frame(float scale);

private:
    static constexpr size_t kFrames = 4;
    struct Slot {
        std::vector<GLuint> queries;  // made as needed, reused
        size_t used = 0;
        bool pending = false;  // closed, results not read yet
        float scale = 1.0f;
        size_t frame = 0;  // which frame it holds
    };
    Slot& current() { return slots_[frame_ % kFrames]; }

    std::array<Slot, kFrames> slots_;
    size_t frame_ = 0;   // the frame being drawn
    bool open_ = false;  // a query is active
};

}  // namespace pv::render
