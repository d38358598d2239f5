#include "io/run_recorder.hpp"

#include <sys/resource.h>

#include <limits>

#include "core/units.hpp"
#include "core/version.hpp"

namespace hlpm {

const std::vector<std::string>& crack_tip_columns() {
  static const std::vector<std::string> c = {
      "time_ms",         "tip_x_cm",     "tip_y_cm",          "length_projected_cm", "length_path_cm",
      "speed_m_per_s",   "broken_bonds", "microcracks_ahead", "roughness_cm",        "max_fracture_density"};
  return c;
}

const std::vector<std::string>& energy_columns() {
  static const std::vector<std::string> c = {"time_ms",    "kinetic_J",    "bond_potential_J", "external_work_J",
                                             "released_J", "dissipated_J", "balance_error",    "grip_force_N"};
  return c;
}

RunRecorder::RunRecorder(const std::filesystem::path& dir, const Archive* resume)
    : crack_(open_run_csv(dir / "crack_tip.csv", crack_tip_columns(), resume, "recorder/crack_tip")),
      energy_(open_run_csv(dir / "energy.csv", energy_columns(), resume, "recorder/energy")) {
  if (resume) restore_fields(*this, *resume, "recorder/");
}

void RunRecorder::transfer(Transfer& t) {
  t("crack_tip", crack_);
  t("energy", energy_);
  t("samples", samples_);
}

void RunRecorder::on_sample(const Sample& s, const Simulation&) {
  const double ms = s.time / units::s_per_ms;
  const CrackReading& c = s.crack;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  crack_.row({ms, c.main_crack ? c.tip_x : nan, c.main_crack ? c.tip_y : nan, c.length_projected, c.length_path,
              s.speed / units::cm_per_m, static_cast<double>(c.broken_bonds), static_cast<double>(c.microcracks_ahead),
              c.roughness, s.max_fracture_density});
  const EnergyReading& e = s.energy;
  const double J = 1.0 / units::erg_per_J;
  energy_.row({ms, e.kinetic * J, e.potential * J, e.external_work * J, e.released * J, e.dissipated * J,
               e.balance_error(), s.grip_force / units::dyn_per_N});
  last_ = s;
  ++samples_;
}

void RunRecorder::close() {
  crack_.close();
  energy_.close();
}

namespace {
nlohmann::ordered_json ms_or_null(const std::optional<double>& t) {
  return t ? nlohmann::ordered_json(*t / units::s_per_ms) : nlohmann::ordered_json(nullptr);
}
}  // namespace

nlohmann::ordered_json summary_json(const RunSummary& r, const RunFacts& f, const Sample* last) {
  nlohmann::ordered_json j;
  j["scene"] = f.scene_name;
  j["hlpm_version"] = hlpm_version();
  j["status"] = f.status;
  if (!f.failure.empty()) j["failure"] = f.failure;
  j["crack_initiation_time_ms"] = ms_or_null(r.crack_initiation_time);
  j["first_break_time_ms"] = ms_or_null(r.first_break_time);
  j["cut_through_time_ms"] = ms_or_null(r.cut_through_time);
  j["grip_force_drop_time_ms"] = ms_or_null(r.grip_force_drop_time);
  j["mean_crack_speed_m_per_s"] =
      r.mean_crack_speed ? nlohmann::ordered_json(*r.mean_crack_speed / units::cm_per_m) : nlohmann::ordered_json(nullptr);
  j["max_crack_speed_m_per_s"] = r.max_crack_speed / units::cm_per_m;
  j["roughness_cm"] = r.roughness;
  j["microcracks_max"] = r.microcracks_max;
  j["broken_bonds"] = last ? last->crack.broken_bonds : 0;
  j["final_tip_x_cm"] = last && last->crack.main_crack ? nlohmann::ordered_json(last->crack.tip_x) : nullptr;
  j["final_length_projected_cm"] = last ? last->crack.length_projected : 0.0;
  if (!f.crack_join.empty()) j["crack_join"] = f.crack_join;
  // The lattice's long-wave speeds, to read crack speeds against (null for several materials).
  const auto speed = [&f](double LatticeWaveSpeeds::*c) {
    return f.wave_speeds ? nlohmann::ordered_json((*f.wave_speeds).*c / units::cm_per_m) : nlohmann::ordered_json(nullptr);
  };
  j["longitudinal_wave_speed_m_per_s"] = speed(&LatticeWaveSpeeds::longitudinal);
  j["shear_wave_speed_m_per_s"] = speed(&LatticeWaveSpeeds::shear);
  j["rayleigh_speed_m_per_s"] = speed(&LatticeWaveSpeeds::rayleigh);
  j["peak_grip_force_N"] = r.peak_grip_force / units::dyn_per_N;
  j["energy_balance_error"] = last ? last->energy.balance_error() : 0.0;
  j["max_energy_balance_error"] = r.max_abs_balance_error;
  j["min_bond_length_ratio"] = r.min_bond_length_ratio;
  j["particles"] = f.particles;
  j["bonds"] = f.bonds;
  j["steps"] = r.steps;
  j["end_time_ms"] = r.end_time / units::s_per_ms;
  j["dt_s"] = f.dt;
  j["dt_stable_s"] = f.stable_dt;
  j["dt_final_s"] = r.final_dt;
  j["step_changes"] = r.step_changes;
  j["step_fraction"] = f.step_fraction;
  if (!f.precision.empty()) j["precision"] = f.precision;
  j["threads"] = f.threads;
  j["effects"] = f.effects;
  j["wall_time_s"] = f.wall_time_s;
  j["particle_steps_per_s"] =
      f.wall_time_s > 0 ? static_cast<double>(f.particles) * static_cast<double>(r.steps) / f.wall_time_s : 0.0;
  j["peak_rss_mb"] = f.peak_rss_mb;
  return j;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace hlpm
