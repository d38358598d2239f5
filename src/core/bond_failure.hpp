#pragma once
// The failure test of a group's bonds, apart from their force law: a tensile limit (the law's
// length, or each bond's own under a scatter of strength, docs/model.md 3.6) and, where the
// material has one, a compressive limit (docs/model.md 3.2). Any law's kernel runs with any
// combination; a bond outside its limits breaks, permanently (docs/model.md 5).
#include <array>
#include <cstddef>

#include "core/lattice.hpp"

namespace hlpm {

// OwnTension: each slot's own tensile limit; Compression: a compressive limit. Both are chosen
// once per evaluation, so a test a group does not have costs nothing in its loop.
template <class T, bool OwnTension, bool Compression>
struct BondFailure {
  T tension2 = 0;      // the law's tensile failure length squared, cm^2
  T compression2 = 0;  // the compressive failure length squared, cm^2 (Compression only)
  std::array<const T*, kDirections> own_tension2{};  // per direction, each slot's (OwnTension only)

  // The test of one row of one direction, slot i of the row at own[i].
  struct Row {
    T tension2, compression2;
    const T* __restrict own;
    bool intact(T r2, int i) const {
      bool within;
      if constexpr (OwnTension) within = r2 <= own[i];
      else within = r2 <= tension2;
      if constexpr (Compression) return within & (r2 >= compression2);
      else return within;
    }
    // The same test from slot i0 of the row on.
    Row from(int i0) const {
      Row r = *this;
      if constexpr (OwnTension) r.own += i0;
      return r;
    }
  };
  Row row(int d, std::size_t first_slot) const {
    return {tension2, compression2, OwnTension ? own_tension2[static_cast<std::size_t>(d)] + first_slot : nullptr};
  }
};

}  // namespace hlpm
