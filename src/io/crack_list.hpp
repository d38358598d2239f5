#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/crack_tracker.hpp"

namespace hlpm {

// crack_id, role, start_time_ms, start_x_cm, ..., materials (docs/outputs.md).
const std::vector<std::string>& cracks_columns();

// Writes cracks.csv: one row per crack of the run, in the order they started, as the tracker
// holds them at the end. The file is replaced whole, so a run that stops leaves the last one
// written or none.
void write_cracks_csv(const std::filesystem::path& path, const std::vector<CrackRecord>& cracks,
                      const std::vector<std::string>& material_names);

}  // namespace hlpm
