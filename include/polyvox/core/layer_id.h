// layer_id.h — the name commands, the menu and scene files give a layer: stable for a session,
// never reused within it. A type of its own, so that a layer id cannot be passed where an SVO id,
// an index into the layer list or a count is meant.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>

namespace pv {

struct LayerId {
    uint32_t value = 0;
    friend auto operator<=>(LayerId, LayerId) = default;
};

}  // namespace pv

template <>
struct std::hash<pv::LayerId> {
    size_t operator()(pv::LayerId id) const noexcept { return std::hash<uint32_t>{}(id.value); }
};
