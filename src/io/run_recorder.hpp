#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run_loop.hpp"
#include "core/wave_speeds.hpp"
#include "io/csv_writer.hpp"

namespace hlpm {

// Column names of the run's CSV files; users' scripts read them by these names.
const std::vector<std::string>& crack_tip_columns();
const std::vector<std::string>& energy_columns();

// Writes crack_tip.csv and energy.csv, one row per sample.
class RunRecorder final : public RunObserver {
 public:
  // With resume, continues the files of a stopped run from the checkpoint's rows.
  explicit RunRecorder(const std::filesystem::path& dir, const Archive* resume = nullptr);
  void on_sample(const Sample& s, const Simulation& sim) override;
  void save(Archive& a) const override { save_fields(*this, a, "recorder/"); }
  void transfer(Transfer& t);
  void close();
  const Sample& last() const { return last_; }
  bool has_sample() const { return samples_ > 0; }

 private:
  CsvWriter crack_;
  CsvWriter energy_;
  Sample last_;
  std::size_t samples_ = 0;
};

// What summary.json says about a run besides its RunSummary.
struct RunFacts {
  std::string scene_name;
  std::string status;  // "completed", "failed", "interrupted"
  std::string failure;  // the message when failed
  std::size_t particles = 0, bonds = 0;
  double dt = 0, stable_dt = 0, step_fraction = 0;
  std::string precision;  // of the bond forces: "double" or "single"
  int threads = 1;
  std::vector<std::string> effects;
  double wall_time_s = 0;
  double peak_rss_mb = 0;
  std::string crack_join;  // the scene's crack.join: the rule the crack numbers were measured with
  std::optional<LatticeWaveSpeeds> wave_speeds;  // of a body of one material (body_wave_speeds)
};

nlohmann::ordered_json summary_json(const RunSummary& summary, const RunFacts& facts, const Sample* last);

// Peak resident memory of this process, MiB.
double peak_rss_mb();

}  // namespace hlpm
