#include "polyvox/interchange/frame_loop.h"

#include "polyvox/interchange/session.h"

namespace pv::interchange {

FrameLoopTotals run_frames(FrameSource& source, Presenter& presenter, PaintingSession& session) {
    FrameLoopTotals totals;
    while (std::optional<FrameStart> frame = source.begin_frame()) {
        // The tick runs whether or not a picture is wanted: input and painting never wait on the
        // compositor, and a segment painted now is in the Voxel State before its frame is drawn.
        const FrameReport report = session.frame(frame->input, frame->dt_s);
        totals.segments += report.segments;
        session.upload();
        if (frame->render) {
            frame->clip = session.clip_planes(frame->input.head.position, frame->min_near);
            for (int eye = 0; eye < presenter.eye_count(); ++eye) {
                const gl::EyeView view = presenter.bind_eye(*frame, eye);
                session.draw_eye(view);
                presenter.finish_eye(*frame, eye);
            }
            ++totals.rendered;
        }
        session.end_frame();
        presenter.end_frame(*frame, report);
        ++totals.frames;
    }
    return totals;
}

}  // namespace pv::interchange
