#pragma once
#include <cstdint>

#include "core/option_names.hpp"

namespace hlpm {

// The arithmetic of the axial bond forces (docs/model.md 2.1). Positions, velocities, the
// leapfrog, the energy books and every other effect stay double in both.
enum class Precision : std::uint8_t { Double, Single };

inline constexpr OptionName<Precision> kPrecisionNames[] = {{"double", Precision::Double},
                                                            {"single", Precision::Single}};
inline const char* precision_name(Precision p) { return option_name(kPrecisionNames, p); }

}  // namespace hlpm
