#pragma once

namespace hlpm {

// One visitor from one lambda per alternative, for std::visit: with no catch-all among them, an
// alternative left out is a compile error, so every place that depends on the law names each.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace hlpm
