#include "io/indenter_recorder.hpp"

#include <algorithm>

#include "core/units.hpp"

namespace hlpm {

const std::vector<std::string>& indenter_columns() {
  static const std::vector<std::string> c = {
      "time_ms",           "tip_x_cm",          "tip_y_cm", "displacement_cm", "velocity_x_m_per_s", "velocity_y_m_per_s",
      "contact_force_x_N", "contact_force_y_N", "contacts", "kinetic_J",       "contact_energy_J"};
  return c;
}

IndenterRecorder::IndenterRecorder(const std::filesystem::path& dir, const RigidIndenter& indenter,
                                   const Archive* resume)
    : csv_(open_run_csv(dir / "indenter.csv", indenter_columns(), resume, "indenter/csv")),
      indenter_(indenter),
      min_tip_y_(indenter.definition().tip[1]) {
  if (resume) restore_fields(*this, *resume, "indenter/");
}

void IndenterRecorder::transfer(Transfer& t) {
  t("csv", csv_);
  t("peak_force", peak_force_);
  t("peak_force_time", peak_force_time_);
  t("peak_force_displacement", peak_force_displacement_);
  t("max_displacement", max_displacement_);
  t("touched", touched_);
  t("released", released_);
  t("contact_start", contact_start_);
  t("contact_end", contact_end_);
  t("contact_tip_y", contact_tip_y_);
  t("impact_velocity", impact_velocity_);
  t("rebound_velocity", rebound_velocity_);
  t("min_tip_y", min_tip_y_);
  t("final_velocity", final_velocity_);
}

void IndenterRecorder::on_sample(const Sample& s, const Simulation& sim) {
  const IndenterReading& r = indenter_.reading();
  const double displacement = indenter_.definition().tip[1] - r.tip[1];
  const double push = r.contact_force[1];  // the body's push on the striker, up
  const bool in_contact = r.contacts > 0;
  if (in_contact && !touched_) {
    touched_ = true;
    contact_start_ = s.time;
    contact_tip_y_ = r.tip[1];
    impact_velocity_ = r.velocity[1];
  }
  // The rebound: the first sample out of contact, after one in it, with the striker moving up.
  // A sample out of contact on the way down is chatter (the face rings away and comes back) or
  // the specimen giving way; a later touch (a second bounce) does not reopen it.
  if (touched_ && !in_contact && !released_ && r.velocity[1] >= 0) {
    released_ = true;
    contact_end_ = s.time;
    rebound_velocity_ = r.velocity[1];
  }
  if (push > peak_force_) {
    peak_force_ = push;
    peak_force_time_ = s.time;
    peak_force_displacement_ = displacement;
  }
  max_displacement_ = std::max(max_displacement_, displacement);
  final_velocity_ = r.velocity[1];
  min_tip_y_ = std::min(min_tip_y_, r.tip[1]);

  const double m_per_s = 1.0 / units::cm_per_m;
  csv_.row({s.time / units::s_per_ms, r.tip[0], r.tip[1], displacement, r.velocity[0] * m_per_s,
            r.velocity[1] * m_per_s, r.contact_force[0] / units::dyn_per_N, push / units::dyn_per_N,
            static_cast<double>(r.contacts), indenter_.kinetic_energy() / units::erg_per_J,
            indenter_.contact_energy(sim.state()) / units::erg_per_J});
}

void IndenterRecorder::add_to_summary(nlohmann::ordered_json& j) const {
  const double m_per_s = 1.0 / units::cm_per_m;
  nlohmann::ordered_json o;
  o["peak_contact_force_N"] = peak_force_ / units::dyn_per_N;
  o["peak_contact_force_time_ms"] = peak_force_time_ / units::s_per_ms;
  o["displacement_at_peak_cm"] = peak_force_displacement_;
  o["max_displacement_cm"] = max_displacement_;
  if (touched_) {
    o["contact_start_ms"] = contact_start_ / units::s_per_ms;
    o["impact_velocity_m_per_s"] = impact_velocity_ * m_per_s;
    o["max_penetration_cm"] = contact_tip_y_ - min_tip_y_;
  }
  if (released_) {
    o["contact_duration_ms"] = (contact_end_ - contact_start_) / units::s_per_ms;
    o["rebound_velocity_m_per_s"] = rebound_velocity_ * m_per_s;
    if (impact_velocity_ != 0) o["restitution"] = -rebound_velocity_ / impact_velocity_;
  }
  o["final_velocity_m_per_s"] = final_velocity_ * m_per_s;
  j["indenter"] = o;
}

}  // namespace hlpm
