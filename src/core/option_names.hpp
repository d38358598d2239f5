#pragma once
#include <cstddef>

namespace hlpm {

// The name a scene file or an output gives each value of an enumerated option.
template <class E>
struct OptionName {
  const char* name;
  E value;
};

template <class E, std::size_t N>
constexpr const char* option_name(const OptionName<E> (&names)[N], E value) {
  for (const auto& n : names)
    if (n.value == value) return n.name;
  return "?";
}

}  // namespace hlpm
