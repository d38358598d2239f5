#include "io/load_recorder.hpp"

#include "core/units.hpp"

namespace hlpm {

std::vector<std::string> load_displacement_columns(const std::vector<std::string>& material_names) {
  std::vector<std::string> c = {"time_ms", "load_displacement_cm", "load_N", "midspan_bottom_deflection_cm"};
  for (const std::string& m : material_names) c.push_back("broken_bonds_" + m);
  c.push_back("interface_broken_bonds");
  return c;
}

LoadRecorder::LoadRecorder(const std::filesystem::path& dir, const Simulation& sim, const LoadSetup& load,
                           std::vector<std::string> material_names, std::vector<bool> material_brittle,
                           const Archive* resume)
    : csv_(open_run_csv(dir / "load_displacement.csv", load_displacement_columns(material_names), resume,
                        "load/csv_bytes")),
      load_(load),
      names_(std::move(material_names)),
      brittle_(std::move(material_brittle)) {
  const State& s = sim.state();
  const std::uint32_t k = sim.motions()[load_.motion].particles().front();
  load_x0_ = s.x[k];
  load_y0_ = s.y[k];
  bottom_x0_ = s.x[load_.bottom_particle];
  bottom_y0_ = s.y[load_.bottom_particle];
  broken_.assign(names_.size(), 0);
  particle_node_.assign(s.size(), -1);
  if (!resume) return;
  const Archive& a = *resume;
  std::vector<std::int64_t> broken(broken_.size());
  a.get("load/broken", broken);
  broken_.assign(broken.begin(), broken.end());
  interface_broken_ = static_cast<std::size_t>(a.get_int("load/interface_broken"));
  a.get("load/particle_node", particle_node_);
  a.get("load/parent", sets_.parents(), true);
  a.get("load/brittle_origin", brittle_origin_, true);
  a.get("load/layer_bond", layer_bond_, true);
  entered_ = a.get_int("load/entered") != 0;
  has_sample_ = a.get_int("load/has_sample") != 0;
  std::vector<double> v(7);
  a.get("load/values", v);
  peak_load_ = v[0];
  peak_displacement_ = v[1];
  work_ = v[2];
  sampled_area_ = v[3];
  last_load_ = v[4];
  last_displacement_ = v[5];
}

void LoadRecorder::save(Archive& a) const {
  a.put_int("load/csv_bytes", static_cast<std::int64_t>(csv_.bytes()));
  a.put("load/broken", std::vector<std::int64_t>(broken_.begin(), broken_.end()));
  a.put_int("load/interface_broken", static_cast<std::int64_t>(interface_broken_));
  a.put("load/particle_node", particle_node_);
  a.put("load/parent", sets_.parents());
  a.put("load/brittle_origin", brittle_origin_);
  a.put("load/layer_bond", layer_bond_);
  a.put_int("load/entered", entered_ ? 1 : 0);
  a.put_int("load/has_sample", has_sample_ ? 1 : 0);
  a.put("load/values", std::vector<double>{peak_load_, peak_displacement_, work_, sampled_area_, last_load_,
                                           last_displacement_, 0.0});
}

void LoadRecorder::on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) {
  const Body& body = sim.body();
  const TriangularLattice& lat = body.lattice;
  for (const BreakEvent& e : breaks) {
    const auto [k, kp] = lat.bond_ends(e.slot);
    const int ma = body.material[k], mb = body.material[kp];
    const bool inside = ma == mb;
    if (inside) ++broken_[static_cast<std::size_t>(ma)];
    else ++interface_broken_;

    const int node = sets_.add();
    brittle_origin_.push_back(inside && brittle_[static_cast<std::size_t>(ma)] ? 1 : 0);
    layer_bond_.push_back(inside && !brittle_[static_cast<std::size_t>(ma)] ? 1 : 0);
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

  std::vector<double> row = {s.time / units::s_per_ms, displacement, load / units::dyn_per_N, deflection};
  for (std::size_t m : broken_) row.push_back(static_cast<double>(m));
  row.push_back(static_cast<double>(interface_broken_));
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
  // Supports hold a component at rest and do no work, so the prescribed motions' work is the
  // load's: the area under its load-displacement curve at every step, not only at the samples.
  j["energy_absorbed_J"] = work_ * J;
  j["energy_absorbed_sampled_J"] = sampled_area_ * J;
  nlohmann::ordered_json by;
  for (std::size_t m = 0; m < names_.size(); ++m) by[names_[m]] = broken_[m];
  j["broken_bonds_by_material"] = by;
  j["interface_broken_bonds"] = interface_broken_;
  j["crack_entered_layer"] = entered_;
}

}  // namespace hlpm
