#include "polyvox/xr/session_state.h"

namespace pv::xr {

const char* state_name(XrSessionState state) {
    switch (state) {
        case XR_SESSION_STATE_UNKNOWN:
            return "UNKNOWN";
        case XR_SESSION_STATE_IDLE:
            return "IDLE";
        case XR_SESSION_STATE_READY:
            return "READY";
        case XR_SESSION_STATE_SYNCHRONIZED:
            return "SYNCHRONIZED";
        case XR_SESSION_STATE_VISIBLE:
            return "VISIBLE";
        case XR_SESSION_STATE_FOCUSED:
            return "FOCUSED";
        case XR_SESSION_STATE_STOPPING:
            return "STOPPING";
        case XR_SESSION_STATE_LOSS_PENDING:
            return "LOSS_PENDING";
        case XR_SESSION_STATE_EXITING:
            return "EXITING";
        default:
            return "XrSessionState(?)";
    }
}

const char* to_string(SessionAction action) {
    switch (action) {
        case SessionAction::kNone:
            return "none";
        case SessionAction::kBegin:
            return "begin";
        case SessionAction::kEnd:
            return "end";
        case SessionAction::kRequestExit:
            return "request-exit";
        case SessionAction::kRebuild:
            return "rebuild";
        case SessionAction::kExit:
            return "exit";
    }
    return "?";
}

SessionStateMachine::SessionStateMachine(Logger log) : log_(std::move(log)) {}

void SessionStateMachine::log(const std::string& line) const {
    if (log_) log_(line);
}

SessionAction SessionStateMachine::on_state_changed(XrSessionState next) {
    log(std::string("session state ") + state_name(state_) + " -> " + state_name(next));
    state_ = next;
    if (!history_.empty()) history_ += ' ';
    history_ += state_name(next);
    switch (next) {
        case XR_SESSION_STATE_READY:
            if (running_) return SessionAction::kNone;
            running_ = true;
            // A quit asked for before READY still lets the session begin, so it can end cleanly.
            return SessionAction::kBegin;
        case XR_SESSION_STATE_IDLE:
            // Stopped by the runtime while a quit was pending that it never heard of: nothing to wait for.
            if (quit_requested_ && !exit_requested_ && !running_ &&
                history_.find("STOPPING") != std::string::npos) {
                exit_ = true;
                return SessionAction::kExit;
            }
            return SessionAction::kNone;
        case XR_SESSION_STATE_STOPPING:
            if (!running_) return SessionAction::kNone;
            running_ = false;
            return SessionAction::kEnd;
        case XR_SESSION_STATE_LOSS_PENDING:
            // The session is gone whatever we do; running_ drops so no more frames are submitted.
            running_ = false;
            rebuild_ = !quit_requested_;
            exit_ = quit_requested_;
            return quit_requested_ ? SessionAction::kExit : SessionAction::kRebuild;
        case XR_SESSION_STATE_EXITING:
            running_ = false;
            exit_ = true;
            return SessionAction::kExit;
        default:
            return SessionAction::kNone;
    }
}

SessionAction SessionStateMachine::on_instance_loss_pending() {
    log(std::string("instance loss pending in state ") + state_name(state_));
    running_ = false;
    rebuild_ = !quit_requested_;
    exit_ = quit_requested_;
    return quit_requested_ ? SessionAction::kExit : SessionAction::kRebuild;
}

SessionAction SessionStateMachine::request_quit() {
    if (quit_requested_) return SessionAction::kNone;
    quit_requested_ = true;
    log(std::string("quit requested in state ") + state_name(state_));
    if (running_) {
        exit_requested_ = true;
        return SessionAction::kRequestExit;
    }
    // Not begun (IDLE, UNKNOWN) or already stopping: nothing to hand back to the runtime.
    if (state_ == XR_SESSION_STATE_STOPPING) return SessionAction::kNone;
    exit_ = true;
    return SessionAction::kExit;
}

}  // namespace pv::xr
