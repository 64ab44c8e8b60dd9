// start_clock.h — seconds since the process started, for the "first frame after" line that tells
// the artist (and scripts/bench) how long start-up took.
#pragma once

#include <string>

namespace pv::app {
// Measured from the static initialisation of this program (before main), on the steady clock.
double seconds_since_start();
// "polyvox: first frame after 1.23 s", said once by each interactive mode.
std::string first_frame_line();
}  // namespace pv::app
