// stop_signals.h — SIGTERM, SIGINT and SIGHUP as a request to stop (issue 14): the handler only
// records the signal (async-signal-safe); the frame sources read it at the next frame and end, the
// frame finishes, the recovery file and the outputs asked for are written, and polyvox exits with
// 128 + the signal's number (docs/xr.md, "Signals"). A second signal ends polyvox at once.
#pragma once

#include <string>

namespace pv::app {

// While one lives, the first of the three signals is recorded instead of ending the process. The
// first one made blocks them in the calling thread (so in every thread made after it: make it
// before any other thread) and starts the thread that waits for them. Outside its life, and for a
// second signal, the signal's default action ends polyvox.
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;
};

// The first stop signal received (0: none).
int stop_signal();
inline bool stop_requested() { return stop_signal() != 0; }
// "SIGTERM", "SIGINT", "SIGHUP", else "signal N".
std::string signal_name(int signal);
// The exit status of a run a signal stopped: 128 + its number (SIGHUP 129, SIGINT 130, SIGTERM 143).
inline int signal_exit_status(int signal) { return 128 + signal; }

}  // namespace pv::app
