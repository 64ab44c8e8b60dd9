// key_hold.h — keys (and buttons) from press and release events with their times, turned into
// what one frame needs: how long each was held during the frame, and whether it was down at any
// moment of it. Reading key states once a frame loses a tap between two frames and moves by whole
// frames at low frame rates; this sees every press and moves by the time a key was really held.
#pragma once

#include <unordered_map>

namespace pv::input {

class KeyHold {
public:
    // Events, in order, at times (seconds, any clock that only goes forward) not before the
    // frame's start.
    void press(int key, double t);
    void release(int key, double t);
    // Seconds `key` was held between the frame's start and `now`.
    double held_s(int key, double now) const;
    // Down now, or pressed at some moment since the frame started (a tap counts once).
    bool active(int key) const;
    bool down(int key) const;
    // Starts the next frame at `now`.
    void next_frame(double now);

private:
    struct Key {
        bool down = false;
        bool tapped = false;       // pressed during this frame
        double since = 0.0;        // when it went down
        double held_before = 0.0;  // this frame's closed intervals
    };
    std::unordered_map<int, Key> keys_;
    double frame_start_ = 0.0;
};

}  // namespace pv::input
