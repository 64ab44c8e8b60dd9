#include "polyvox/xr/session_state.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using pv::xr::SessionAction;

struct Recorder {
    std::vector<std::string> lines;
    pv::xr::SessionStateMachine machine{[this](const std::string& l) { lines.push_back(l); }};
};

TEST(SessionState, NormalLifecycleBeginsRunsAndExitsCleanly) {
    Recorder r;
    auto& m = r.machine;
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_IDLE), SessionAction::kNone);
    EXPECT_FALSE(m.frames_allowed());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_READY), SessionAction::kBegin);
    EXPECT_TRUE(m.frames_allowed());
    EXPECT_FALSE(m.input_allowed());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_SYNCHRONIZED), SessionAction::kNone);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_VISIBLE), SessionAction::kNone);
    EXPECT_FALSE(m.input_allowed());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_FOCUSED), SessionAction::kNone);
    EXPECT_TRUE(m.input_allowed());
    EXPECT_EQ(m.request_quit(), SessionAction::kRequestExit);
    EXPECT_EQ(m.request_quit(), SessionAction::kNone);  // once
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_VISIBLE), SessionAction::kNone);
    EXPECT_FALSE(m.input_allowed());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_SYNCHRONIZED), SessionAction::kNone);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_STOPPING), SessionAction::kEnd);
    EXPECT_FALSE(m.frames_allowed());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_IDLE), SessionAction::kNone);
    EXPECT_FALSE(m.exit_pending());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_EXITING), SessionAction::kExit);
    EXPECT_TRUE(m.exit_pending());
    EXPECT_FALSE(m.rebuild_pending());
    EXPECT_EQ(m.history(),
              "IDLE READY SYNCHRONIZED VISIBLE FOCUSED VISIBLE SYNCHRONIZED STOPPING IDLE EXITING");
}

TEST(SessionState, EveryTransitionIsLoggedOldToNew) {
    Recorder r;
    r.machine.on_state_changed(XR_SESSION_STATE_IDLE);
    r.machine.on_state_changed(XR_SESSION_STATE_READY);
    ASSERT_EQ(r.lines.size(), 2u);
    EXPECT_EQ(r.lines[0], "session state UNKNOWN -> IDLE");
    EXPECT_EQ(r.lines[1], "session state IDLE -> READY");
}

TEST(SessionState, LossPendingAsksForARebuild) {
    Recorder r;
    auto& m = r.machine;
    m.on_state_changed(XR_SESSION_STATE_IDLE);
    m.on_state_changed(XR_SESSION_STATE_READY);
    m.on_state_changed(XR_SESSION_STATE_FOCUSED);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_LOSS_PENDING), SessionAction::kRebuild);
    EXPECT_TRUE(m.rebuild_pending());
    EXPECT_FALSE(m.exit_pending());
    EXPECT_FALSE(m.frames_allowed());  // no frames into a lost session
}

TEST(SessionState, InstanceLossRebuildsUnlessQuitting) {
    pv::xr::SessionStateMachine a, b;
    EXPECT_EQ(a.on_instance_loss_pending(), SessionAction::kRebuild);
    b.request_quit();
    EXPECT_EQ(b.on_instance_loss_pending(), SessionAction::kExit);
    EXPECT_FALSE(b.rebuild_pending());
}

TEST(SessionState, QuitBeforeReadyLeavesAtOnce) {
    pv::xr::SessionStateMachine m;
    m.on_state_changed(XR_SESSION_STATE_IDLE);
    EXPECT_EQ(m.request_quit(), SessionAction::kExit);
    EXPECT_TRUE(m.exit_pending());
}

TEST(SessionState, RuntimeStoppingWithoutARequestEndsAndWaitsForReadyAgain) {
    pv::xr::SessionStateMachine m;
    m.on_state_changed(XR_SESSION_STATE_IDLE);
    m.on_state_changed(XR_SESSION_STATE_READY);
    m.on_state_changed(XR_SESSION_STATE_FOCUSED);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_STOPPING), SessionAction::kEnd);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_IDLE), SessionAction::kNone);
    EXPECT_FALSE(m.exit_pending());
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_READY), SessionAction::kBegin);  // e.g. headset back on
}

TEST(SessionState, QuitWhileStoppedByTheRuntimeExitsAtIdle) {
    pv::xr::SessionStateMachine m;
    m.on_state_changed(XR_SESSION_STATE_IDLE);
    m.on_state_changed(XR_SESSION_STATE_READY);
    m.on_state_changed(XR_SESSION_STATE_STOPPING);
    EXPECT_EQ(m.request_quit(), SessionAction::kNone);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_IDLE), SessionAction::kExit);
    EXPECT_TRUE(m.exit_pending());
}

TEST(SessionState, DuplicateReadyDoesNotBeginTwice) {
    pv::xr::SessionStateMachine m;
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_READY), SessionAction::kBegin);
    EXPECT_EQ(m.on_state_changed(XR_SESSION_STATE_READY), SessionAction::kNone);
}

}  // namespace
