#pragma once
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/disjoint_sets.hpp"
#include "core/run_loop.hpp"
#include "io/csv_writer.hpp"
#include "core/prescribed_motion.hpp"

namespace hlpm {

// time_ms, load_displacement_cm, load_N, midspan_bottom_deflection_cm, broken_bonds_<material>...,
// interface_broken_bonds, support_reaction_N, load_filtered_N, midspan_relative_deflection_cm.
std::vector<std::string> load_displacement_columns(const std::vector<std::string>& material_names);

// Writes load_displacement.csv for a scene with a displacement-controlled load (docs/model.md 4) and
// follows the damage by material: bonds broken inside each material and across interfaces,
// and whether a crack that started in a substrate (a material of a quasi-brittle law) broke
// bonds inside a layer (a material of the Lennard-Jones law). Cracks are clusters of broken
// bonds joined when they share a particle, as in the crack tracker; a cluster started where its
// oldest bond broke.
class LoadRecorder final : public RunObserver {
 public:
  LoadRecorder(const std::filesystem::path& dir, const Simulation& sim, const LoadSetup& load,
               std::vector<std::string> material_names, const Archive* resume = nullptr);
  void on_sample(const Sample& s, const Simulation& sim) override;
  void save(Archive& a) const override { save_fields(*this, a, "load/"); }
  void transfer(Transfer& t);
  void on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) override;
  void close() { csv_.close(); }

  // peak_load_N, displacement_at_peak_cm, energy_absorbed_J, broken_bonds_by_material,
  // interface_broken_bonds, crack_entered_layer.
  void add_to_summary(nlohmann::ordered_json& j) const;

  double peak_load() const { return peak_load_; }                // dyn
  double peak_filtered_load() const { return peak_filtered_; }   // dyn
  double displacement_at_peak() const { return peak_displacement_; }  // cm
  double energy_absorbed() const { return work_; }               // erg
  const std::vector<std::size_t>& broken_by_material() const { return broken_; }
  std::size_t interface_broken() const { return interface_broken_; }
  bool crack_entered_layer() const { return entered_; }

 private:
  // The supports' push on the body along -direction (up for a downward load), dyn.
  double support_reaction(const Simulation& sim) const;

  CsvWriter csv_;
  LoadSetup load_;
  std::vector<std::string> names_;
  std::vector<bool> substrate_;  // per material: a substrate, else a layer
  double load_x0_, load_y0_, bottom_x0_, bottom_y0_;
  std::vector<std::size_t> broken_;
  std::size_t interface_broken_ = 0;
  std::size_t compressive_broken_ = 0;  // bonds that broke shorter than their rest length (crushed)
  std::vector<std::int32_t> particle_node_;
  DisjointSets sets_;  // the cracks, over broken bonds
  std::vector<std::uint8_t> brittle_origin_, layer_bond_;  // per node, valid at its root
  bool entered_ = false;
  double peak_load_ = 0, peak_displacement_ = 0;
  double work_ = 0;          // erg: the load's work, summed every step by the simulation
  double sampled_area_ = 0;  // erg: trapezoids over the samples, a check on work_
  double last_load_ = 0, last_displacement_ = 0;
  bool has_sample_ = false;
  std::vector<double> support_x0_, support_y0_;
  std::deque<std::array<double, 2>> window_;  // (time s, load dyn) of the samples in the filter window
  double peak_filtered_ = 0, peak_filtered_time_ = 0;
  std::optional<std::array<double, 3>> first_break_;  // time s, bond midpoint x, y cm (reference)
};

}  // namespace hlpm
