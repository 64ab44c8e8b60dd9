// overloaded.h — the usual helper for std::visit with one lambda per alternative.
#pragma once

namespace pv {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace pv
