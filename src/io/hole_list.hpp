#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/hole_field.hpp"

namespace hlpm {

// One field's placed circles, as a scene's [[hole_field]] holds them.
struct PlacedField {
  std::string material;  // empty: holes
  std::vector<Circle> circles;
};

// field, kind, x_cm, y_cm, radius_cm (docs/outputs.md).
const std::vector<std::string>& holes_columns();

// Writes holes.csv: one row per circle of every field, in the fields' order and each field's
// placing order (largest first). Replaced whole.
void write_holes_csv(const std::filesystem::path& path, const std::vector<PlacedField>& fields);

}  // namespace hlpm
