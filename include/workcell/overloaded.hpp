// One visitor from several lambdas, for std::visit over the variants of typed steps and events.
#pragma once

namespace workcell {

template <typename... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <typename... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace workcell
