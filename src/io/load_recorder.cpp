#include "io/load_recorder.hpp"

#include "core/overloaded.hpp"
#include "core/units.hpp"

namespace hlpm {

namespace {

// crack_entered_layer (docs/outputs.md): a retrofitted beam's substrate is a material of a
// quasi-brittle law (the linear elastic-brittle beam of docs/model.md 6.3, or a cohesive one);
// its layers are the materials of the Lennard-Jones law.
bool substrate(const BondLaw& law) {
  return law.visit(Overloaded{[](const LennardJonesLaw&) { return false; }, [](const LinearBrittleLaw&) { return true; },
                              [](const CohesiveLaw&) { return true; }});
}

}  // namespace

std::vector<std::string> load_displacement_columns(const std::vector<std::string>& material_names) {
  std::vector<std::string> c = {"time_ms", "load_displacement_cm", "load_N", "midspan_bottom_deflection_cm"};
  for (const std::string& m : material_names) c.push_back("broken_bonds_" + m);
  c.push_back("interface_broken_bonds");
  c.push_back("support_reaction_N");
  c.push_back("load_filtered_N");
  c.push_back("midspan_relative_deflection_cm");
  return c;
}

LoadRecorder::LoadRecorder(const std::filesystem::path& dir, const Simulation& sim, const LoadSetup& load,
                           std::vector<std::string> material_names, const Archive* resume)
    : csv_(open_run_csv(dir / "load_displacement.csv", load_displacement_columns(material_names), resume, "load/csv")),
      load_(load),
      names_(std::move(material_names)) {
  for (const Material& m : sim.body().materials) substrate_.push_back(substrate(m.law));
  const State& s = sim.state();
  const std::uint32_t k = sim.motions()[load_.motion].particles().front();
  load_x0_ = s.x[k];
  load_y0_ = s.y[k];
  bottom_x0_ = s.x[load_.bottom_particle];
  bottom_y0_ = s.y[load_.bottom_particle];
  broken_.assign(names_.size(), 0);
  particle_node_.assign(s.size(), -1);
  for (std::uint32_t p : load_.support_particles) {
    support_x0_.push_back(s.x[p]);
    support_y0_.push_back(s.y[p]);
  }
  if (resume) restore_fields(*this, *resume, "load/");
}

void LoadRecorder::transfer(Transfer& t) {
  t("csv", csv_);
  t("broken", broken_);
  t("interface_broken", interface_broken_);
  t("compressive_broken", compressive_broken_);
  t("particle_node", particle_node_);
  t("parent", sets_.parents(), Length::Any);
  t("brittle_origin", brittle_origin_, Length::Any);
  t("layer_bond", layer_bond_, Length::Any);
  t("entered", entered_);
  t("has_sample", has_sample_);
  t("peak_load", peak_load_);
  t("peak_displacement", peak_displacement_);
  t("work", work_);
  t("sampled_area", sampled_area_);
  t("last_load", last_load_);
  t("last_displacement", last_displacement_);
  t("filter", window_);
  t("peak_filtered", peak_filtered_);
  t("peak_filtered_time", peak_filtered_time_);
  t("first_break", first_break_);
}

double LoadRecorder::support_reaction(const Simulation& sim) const {
  const auto& dir = load_.direction;
  double push = 0;
  for (std::size_t m : load_.support_motions) {
    const auto r = sim.reaction(m);
    push -= r[0] * dir[0] + r[1] * dir[1];
  }
  std::array<double, 2> tools{0.0, 0.0};
  for (const auto& e : sim.effects()) e->add_support_reaction(tools);
  push -= tools[0] * dir[0] + tools[1] * dir[1];
  return push;
}

void LoadRecorder::on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) {
  const Body& body = sim.body();
  const TriangularLattice& lat = body.lattice;
  for (const BreakEvent& e : breaks) {
    const auto [k, kp] = lat.bond_ends(e.slot);
    if (!first_break_) {
      const auto a = lat.position(k), b = lat.position(kp);
      first_break_ = std::array<double, 3>{e.time, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
    }
    const int ma = body.material[k], mb = body.material[kp];
    const bool inside = ma == mb;
    if (inside) ++broken_[static_cast<std::size_t>(ma)];
    else ++interface_broken_;
    if (e.compressive) ++compressive_broken_;

    const int node = sets_.add();
    brittle_origin_.push_back(inside && substrate_[static_cast<std::size_t>(ma)] ? 1 : 0);
    layer_bond_.push_back(inside && !substrate_[static_cast<std::size_t>(ma)] ? 1 : 0);
    for (std::size_t p : {k, kp}) {
      if (particle_node_[p] < 0) {
        particle_node_[p] = node;
        continue;
      }
      // The older node stays the root: it holds where the cluster started.
      sets_.unite(node, particle_node_[p], [this](int root, int absorbed) {
        layer_bond_[static_cast<std::size_t>(root)] |= layer_bond_[static_cast<std::size_t>(absorbed)];
      });
    }
    const auto root = static_cast<std::size_t>(sets_.find(node));
    entered_ = entered_ || (brittle_origin_[root] && layer_bond_[root]);
  }
}

void LoadRecorder::on_sample(const Sample& s, const Simulation& sim) {
  const State& st = sim.state();
  const auto& dir = load_.direction;
  const std::uint32_t k = sim.motions()[load_.motion].particles().front();
  const double displacement = (st.x[k] - load_x0_) * dir[0] + (st.y[k] - load_y0_) * dir[1];
  const auto r = sim.reaction(load_.motion);
  const double load = r[0] * dir[0] + r[1] * dir[1];  // the push along the prescribed motion
  const std::uint32_t b = load_.bottom_particle;
  const double deflection = (st.x[b] - bottom_x0_) * dir[0] + (st.y[b] - bottom_y0_) * dir[1];

  // The trailing mean over the filter window (docs/outputs.md): it averages out the vibrations
  // faster than the window that the raw reaction carries.
  // Summed afresh each sample, not kept as a running sum: a resumed run, which rebuilds the
  // window from its checkpoint, then writes the same bits.
  window_.push_back({s.time, load});
  while (window_.size() > 1 && window_.front()[0] <= s.time - load_.filter_window) window_.pop_front();
  double window_sum = 0;
  for (const auto& w : window_) window_sum += w[1];
  const double filtered = window_sum / static_cast<double>(window_.size());
  if (filtered > peak_filtered_) {
    peak_filtered_ = filtered;
    peak_filtered_time_ = s.time;
  }
  double support_deflection = 0;
  for (std::size_t i = 0; i < load_.support_particles.size(); ++i) {
    const std::uint32_t p = load_.support_particles[i];
    support_deflection += (st.x[p] - support_x0_[i]) * dir[0] + (st.y[p] - support_y0_[i]) * dir[1];
  }
  if (!load_.support_particles.empty()) support_deflection /= static_cast<double>(load_.support_particles.size());

  std::vector<double> row = {s.time / units::s_per_ms, displacement, load / units::dyn_per_N, deflection};
  for (std::size_t m : broken_) row.push_back(static_cast<double>(m));
  row.push_back(static_cast<double>(interface_broken_));
  row.push_back(support_reaction(sim) / units::dyn_per_N);
  row.push_back(filtered / units::dyn_per_N);
  row.push_back(deflection - support_deflection);
  csv_.row(row);

  if (load > peak_load_) {
    peak_load_ = load;
    peak_displacement_ = displacement;
  }
  if (has_sample_) sampled_area_ += 0.5 * (load + last_load_) * (displacement - last_displacement_);
  last_load_ = load;
  last_displacement_ = displacement;
  has_sample_ = true;
  work_ = s.energy.external_work;
}

void LoadRecorder::add_to_summary(nlohmann::ordered_json& j) const {
  const double J = 1.0 / units::erg_per_J;
  j["peak_load_N"] = peak_load_ / units::dyn_per_N;
  j["displacement_at_peak_cm"] = peak_displacement_;
  if (first_break_) {
    j["first_break_time_ms"] = (*first_break_)[0] / units::s_per_ms;
    j["first_break_x_cm"] = (*first_break_)[1];
    j["first_break_y_cm"] = (*first_break_)[2];
  }
  j["peak_load_filtered_N"] = peak_filtered_ / units::dyn_per_N;
  j["peak_load_filtered_time_ms"] = peak_filtered_time_ / units::s_per_ms;
  j["load_filter_ms"] = load_.filter_window / units::s_per_ms;
  // Supports hold a component at rest, or are fixed rigid tools, and do no work, so the
  // prescribed motions' work is the load's: the area under its load-displacement curve at every step, not only at the samples.
  j["energy_absorbed_J"] = work_ * J;
  j["energy_absorbed_sampled_J"] = sampled_area_ * J;
  nlohmann::ordered_json by;
  for (std::size_t m = 0; m < names_.size(); ++m) by[names_[m]] = broken_[m];
  j["broken_bonds_by_material"] = by;
  j["compressive_broken_bonds"] = compressive_broken_;
  j["interface_broken_bonds"] = interface_broken_;
  j["crack_entered_layer"] = entered_;
}

}  // namespace hlpm
