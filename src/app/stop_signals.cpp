#include "stop_signals.h"

#include <pthread.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace pv::app {
namespace {

// The signals are blocked in every thread but one that waits for them (sigwait). A handler would
// run on whatever thread the kernel picks, and the system call it interrupts there fails with EINTR
// when it has a timeout, SA_RESTART or not: Monado's IPC client, interrupted in recvmsg, reports the
// OpenXR instance lost. The waiting thread makes no such calls.
volatile std::sig_atomic_t g_signal = 0;
std::atomic<bool> g_active{false};
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};

sigset_t stop_set() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    return set;
}

// For a thread that existed before the mask was set (none in polyvox today): record, as the
// waiting thread does; SA_RESETHAND leaves the second to the default action.
extern "C" void record_signal(int signal) {
    if (g_signal == 0) g_signal = signal;
}

[[noreturn]] void default_action(int signal) {
    std::signal(signal, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, signal);
    pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    raise(signal);  // to this thread, now unblocked: the process ends as it would have
    std::_Exit(128 + signal);
}

void wait_for_signals() {
    const sigset_t set = stop_set();
    for (;;) {
        int signal = 0;
        if (sigwait(&set, &signal) != 0) continue;
        // The first while a mode runs is a request to stop; a second, or one outside, is not caught.
        if (!g_active.load() || g_signal != 0) default_action(signal);
        g_signal = signal;
    }
}

void install_once() {
    struct sigaction action {};
    action.sa_handler = record_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    for (int s : kSignals) sigaction(s, &action, nullptr);
    // Threads inherit the mask: every thread made from here on (PoCL's, the OpenXR runtime's
    // client, Mesa's) leaves the signals to the waiting one.
    const sigset_t set = stop_set();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(wait_for_signals).detach();
}

}  // namespace

StopSignals::StopSignals() {
    static std::once_flag once;
    std::call_once(once, install_once);
    g_active.store(true);
}

StopSignals::~StopSignals() { g_active.store(false); }

int stop_signal() { return g_signal; }

std::string signal_name(int signal) {
    switch (signal) {
        case SIGTERM:
            return "SIGTERM";
        case SIGINT:
            return "SIGINT";
        case SIGHUP:
            return "SIGHUP";
        default:
            return "signal " + std::to_string(signal);
    }
}

}  // namespace pv::app
