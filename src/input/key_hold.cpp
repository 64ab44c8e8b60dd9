#include "polyvox/input/key_hold.h"

#include <algorithm>

namespace pv::input {

void KeyHold::press(int key, double t) {
    Key& k = keys_[key];
    if (k.down) return;  // a repeat
    k.down = true;
    k.tapped = true;
    k.since = t;
}

void KeyHold::release(int key, double t) {
    const auto it = keys_.find(key);
    if (it == keys_.end() || !it->second.down) return;
    Key& k = it->second;
    k.held_before += std::max(0.0, t - std::max(k.since, frame_start_));
    k.down = false;
}

double KeyHold::held_s(int key, double now) const {
    const auto it = keys_.find(key);
    if (it == keys_.end()) return 0.0;
    const Key& k = it->second;
    return k.held_before + (k.down ? std::max(0.0, now - std::max(k.since, frame_start_)) : 0.0);
}

bool KeyHold::active(int key) const {
    const auto it = keys_.find(key);
    return it != keys_.end() && (it->second.down || it->second.tapped);
}

bool KeyHold::down(int key) const {
    const auto it = keys_.find(key);
    return it != keys_.end() && it->second.down;
}

void KeyHold::next_frame(double now) {
    frame_start_ = now;
    for (auto& [key, k] : keys_) {
        k.tapped = k.down;  // down at the frame's start: down during it, whatever comes
        k.held_before = 0.0;
    }
}

}  // namespace pv::input
