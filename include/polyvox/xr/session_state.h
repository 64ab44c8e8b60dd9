// session_state.h — the OpenXR session lifecycle in one place (no OpenXR calls here, so tests drive
// it with synthetic events). XrSession feeds it every state-change event and does what it answers.
//
//   IDLE -> READY           begin the session (xrBeginSession)
//   READY -> SYNCHRONIZED -> VISIBLE -> FOCUSED   frames run from READY on; render when the
//                           runtime says shouldRender; read input only when FOCUSED
//   -> STOPPING             end the session (xrEndSession)
//   -> LOSS_PENDING         tear the session (and instance) down and build them again later
//   -> EXITING              leave the loop
// A quit request (--frames reached, window closed) while running asks the runtime to stop
// (xrRequestExitSession) and waits for STOPPING and EXITING; before READY it leaves at once.
#pragma once

#include <openxr/openxr.h>

#include <functional>
#include <string>

namespace pv::xr {

const char* state_name(XrSessionState state);  // "FOCUSED", ...

// What the caller must do after an event.
enum class SessionAction {
    kNone,
    kBegin,        // xrBeginSession
    kEnd,          // xrEndSession
    kRequestExit,  // xrRequestExitSession
    kRebuild,      // destroy session and instance, then create them again
    kExit,         // leave the frame loop; the app ends
};
const char* to_string(SessionAction action);

class SessionStateMachine {
public:
    using Logger = std::function<void(const std::string&)>;
    explicit SessionStateMachine(Logger log = {});

    // XrEventDataSessionStateChanged.
    SessionAction on_state_changed(XrSessionState next);
    // XrEventDataInstanceLossPending: the runtime is going away; build again after it.
    SessionAction on_instance_loss_pending();
    // The app wants to stop (frame budget reached, window closed, Escape).
    SessionAction request_quit();

    XrSessionState state() const { return state_; }
    bool running() const { return running_; }         // between xrBeginSession and xrEndSession
    bool frames_allowed() const { return running_; }  // xrWaitFrame/BeginFrame/EndFrame may run
    bool input_allowed() const { return state_ == XR_SESSION_STATE_FOCUSED; }
    bool quit_requested() const { return quit_requested_; }
    bool exit_pending() const { return exit_; }
    bool rebuild_pending() const { return rebuild_; }
    // Each state ever entered, in order (for logs and tests).
    const std::string& history() const { return history_; }

private:
    void log(const std::string& line) const;

    Logger log_;
    XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
    bool running_ = false;
    bool quit_requested_ = false;
    bool exit_requested_ = false;  // xrRequestExitSession was called
    bool exit_ = false;
    bool rebuild_ = false;
    std::string history_;
};

}  // namespace pv::xr
