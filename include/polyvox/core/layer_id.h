// layer_id.h — the name commands, the menu and scene files give a layer: stable for a session,
// never reused within it. A type of its own, so that a layer id cannot be passed where an SVO id,
// an index into the layer list or a count is meant.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace pv {

struct LayerId {
    uint32_t value = 0;
    friend auto operator<=>(LayerId, LayerId) = default;
};

// "3": for messages and logs.
inline std::string to_string(LayerId id) { return std::to_string(id.value); }
inline std::ostream& operator<<(std::ostream& out, LayerId id) { return out << id.value; }

}  // namespace pv

template <>
struct std::hash<pv::LayerId> {
    size_t operator()(pv::LayerId id) const noexcept { return std::hash<uint32_t>{}(id.value); }
};
