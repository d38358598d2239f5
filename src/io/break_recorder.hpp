#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/run_loop.hpp"
#include "io/csv_writer.hpp"

namespace hlpm {

// time_ms, x_cm, y_cm, compressive.
const std::vector<std::string>& breaks_columns();

// Writes breaks.csv (output.breaks = true): one row per broken bond, when it broke and where
// (the midpoint of its ends' reference positions), in the order the bonds broke: the crack
// path with its times, from which a branch point or a crack angle is measured
// (docs/validation.md).
class BreakRecorder final : public RunObserver {
 public:
  explicit BreakRecorder(const std::filesystem::path& dir, const Archive* resume = nullptr);
  void on_sample(const Sample&, const Simulation&) override {}
  void on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) override;
  void save(Archive& a) const override { save_fields(*this, a, "breaks/"); }
  void transfer(Transfer& t) { t("file", csv_); }
  void close() { csv_.close(); }

 private:
  CsvWriter csv_;
};

}  // namespace hlpm
