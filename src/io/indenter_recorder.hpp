#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rigid_indenter.hpp"
#include "core/run_loop.hpp"
#include "io/csv_writer.hpp"

namespace hlpm {

// time_ms, tip_x_cm, tip_y_cm, displacement_cm, velocity_x_m_per_s, velocity_y_m_per_s,
// contact_force_x_N, contact_force_y_N, contacts, kinetic_J, contact_energy_J.
const std::vector<std::string>& indenter_columns();

// Writes indenter.csv for a scene with [indenter] (docs/model.md 4.1), the instrumented
// striker of a drop-weight test: its position, velocity and contact force at every sample, and
// the impact's measures for summary.json.
class IndenterRecorder final : public RunObserver {
 public:
  IndenterRecorder(const std::filesystem::path& dir, const RigidIndenter& indenter, const Archive* resume = nullptr);
  void on_sample(const Sample& s, const Simulation& sim) override;
  void save(Archive& a) const override { save_fields(*this, a, "indenter/"); }
  void transfer(Transfer& t);
  void close() { csv_.close(); }

  // The "indenter" object of summary.json (docs/outputs.md).
  void add_to_summary(nlohmann::ordered_json& j) const;

  double peak_force() const { return peak_force_; }  // dyn, of the push along +y on the striker

 private:
  CsvWriter csv_;
  const RigidIndenter& indenter_;
  double peak_force_ = 0, peak_force_time_ = 0, peak_force_displacement_ = 0;
  double max_displacement_ = 0;
  bool touched_ = false, released_ = false;  // in contact at some sample; out of it since
  double contact_start_ = 0, contact_end_ = 0;  // s
  double contact_tip_y_ = 0;  // cm, the tip at the first sample in contact
  double impact_velocity_ = 0, rebound_velocity_ = 0;  // cm/s along y, at the first sample in contact and at the rebound
  double min_tip_y_ = 0;
  double final_velocity_ = 0;  // cm/s along y, at the last sample
};

}  // namespace hlpm
