#include "start_clock.h"

#include <chrono>
#include <cstdio>

namespace pv::app {
namespace {
const std::chrono::steady_clock::time_point kStart = std::chrono::steady_clock::now();
}

double seconds_since_start() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - kStart).count();
}

std::string first_frame_line() {
    char line[64];
    std::snprintf(line, sizeof line, "polyvox: first frame after %.2f s", seconds_since_start());
    return line;
}
}  // namespace pv::app
