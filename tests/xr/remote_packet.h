// remote_packet.h — Monado's remote driver state (`struct r_remote_data`, src/xrt/drivers/remote,
// 376 bytes, little endian): what the remote client sends over TCP port 4242 to set the head and
// both controllers. Every packet replaces the whole state.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "polyvox/input/input_frame.h"

namespace pv::xr::remote {

#pragma pack(push, 1)
struct PoseData {  // 28 bytes
    float q[4];    // x, y, z, w
    float p[3];    // metres
};
struct ViewData {  // 48 bytes
    float fov[4];
    PoseData pose;
    uint8_t pad[4];
};
struct ControllerData {  // 120 bytes
    PoseData pose;
    float linear_velocity[3];
    float angular_velocity[3];
    float hand_curl[5];
    float trigger_value, squeeze_value, squeeze_force;
    float thumbstick[2];
    float trackpad_force;
    float trackpad[2];
    uint8_t hand_tracking_active, active, system_click, system_touch, a_click, a_touch, b_click, b_touch,
        trigger_click, trigger_touch, thumbstick_click, thumbstick_touch, trackpad_touch, pad[3];
};
struct Packet {       // 376 bytes
    uint64_t header;  // "mndrmt3\0", not checked by the service
    ViewData views[2];
    PoseData centre;
    uint8_t per_view_valid, pad[3];
    ControllerData left, right;
};
#pragma pack(pop)
static_assert(sizeof(PoseData) == 28);
static_assert(sizeof(ViewData) == 48);
static_assert(sizeof(ControllerData) == 120);
static_assert(offsetof(Packet, centre) == 104);
static_assert(offsetof(Packet, left) == 136);
static_assert(sizeof(Packet) == 376);

inline PoseData pose_data(const pv::input::Pose& p) {
    return {{p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w},
            {p.position.x, p.position.y, p.position.z}};
}

// The scripted state on top of `base` (the service's own packet: keeps its field of view).
// The remote controllers offer the Valve Index profile, so PolyVox's Index bindings apply: the
// trackpad click is the pad's force, the menu is B, the grip is the squeeze value.
inline Packet packet_for(const pv::input::InputFrame& f, const Packet& base) {
    Packet out = base;
    std::memcpy(&out.header, "mndrmt3", 8);
    out.centre = pose_data(f.head);
    out.per_view_valid = 0;
    ControllerData* hands[2] = {&out.left, &out.right};
    for (int h = 0; h < pv::input::kHandCount; ++h) {
        const pv::input::HandInput& in = f.hands[h];
        ControllerData& c = *hands[h];
        c = ControllerData{};
        c.pose = pose_data(in.grip);
        c.trigger_value = in.trigger;
        c.trigger_click = in.trigger > 0.9f;
        c.trigger_touch = in.trigger > 0.0f;
        c.squeeze_value = in.grip_click ? 1.0f : 0.0f;
        c.trackpad[0] = in.trackpad.x;
        c.trackpad[1] = in.trackpad.y;
        c.trackpad_touch = in.trackpad_touch;
        c.trackpad_force = in.trackpad_click ? 1.0f : 0.0f;
        c.b_click = in.menu_click;
        c.active = in.grip_valid;
    }
    return out;
}

}  // namespace pv::xr::remote
