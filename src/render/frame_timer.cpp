#include "polyvox/render/frame_timer.h"

#include <glad/gl.h>

#include "polyvox/gl/gl_check.h"

namespace pv::render {

GpuFrameTimer::~GpuFrameTimer() {
    for (Slot& s : slots_)
        if (!s.queries.empty()) glDeleteQueries(GLsizei(s.queries.size()), s.queries.data());
}

void GpuFrameTimer::begin() {
    Slot& s = current();
    if (s.pending || open_) return;  // still in flight: this frame goes untimed
    if (s.used == s.queries.size()) {
        GLuint q = 0;
        PV_CHECK_GL(glGenQueries(1, &q));
        s.queries.push_back(q);
    }
    PV_CHECK_GL(glBeginQuery(GL_TIME_ELAPSED, s.queries[s.used]));
    ++s.used;
    open_ = true;
}

void GpuFrameTimer::end() {
    if (!open_) return;
    PV_CHECK_GL(glEndQuery(GL_TIME_ELAPSED));
    open_ = false;
}

std::vector<TimedFrame> GpuFrameTimer::end_frame(float scale) {
    end();
    Slot& s = current();
    if (!s.pending && s.used > 0) {
        s.pending = true;
        s.scale = scale;
        s.frame = frame_;
    }
    ++frame_;
    // Read back, oldest first, every frame whose queries are all done (they finish in order, so
    // the last one says), without waiting.
    std::vector<TimedFrame> done;
    while (true) {
        Slot* oldest = nullptr;
        for (Slot& c : slots_)
            if (c.pending && (oldest == nullptr || c.frame < oldest->frame)) oldest = &c;
        if (oldest == nullptr) break;
        GLint available = 0;
        PV_CHECK_GL(
            glGetQueryObjectiv(oldest->queries[oldest->used - 1], GL_QUERY_RESULT_AVAILABLE, &available));
        if (!available) break;
        GLuint64 total = 0;
        for (size_t i = 0; i < oldest->used; ++i) {
            GLuint64 ns = 0;
            PV_CHECK_GL(glGetQueryObjectui64v(oldest->queries[i], GL_QUERY_RESULT, &ns));
            total += ns;
        }
        done.push_back({double(total) * 1e-6, oldest->scale});
        oldest->used = 0;
        oldest->pending = false;
    }
    return done;
}

}  // namespace pv::render
