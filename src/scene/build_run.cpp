// The effects a scene switches on by a table of its own ([contact], [damping]), and what the
// simulation, the run loop and the tracker need: the time step, when to sample and stop, where
// the main crack starts.
#include <tuple>

#include "core/contact.hpp"
#include "core/damping.hpp"
#include "core/units.hpp"
#include "scene/builders.hpp"

namespace hlpm {

Parts build_contact(const Scene& scene, const Body& body) {
  Parts out;
  if (scene.contact.enabled)
    out.effects.push_back({std::make_unique<Contact>(body, scene.contact.stiffness_dyn_per_cm, scene.contact.skin,
                                                     lightest_particle_mass(body)),
                           kSpansParticleSets});
  return out;
}

Parts build_damping(const Scene& scene) {
  Parts out;
  if (scene.damping.coefficient_per_s > 0)
    out.effects.push_back({std::make_unique<Damping>(scene.damping.coefficient_per_s), kSpansParticleSets});
  return out;
}

SimulationOptions build_step_options(const Scene& scene, double stable_time_step) {
  SimulationOptions o;
  o.time_step = scene.time.step_fraction * stable_time_step;
  o.max_compression = scene.time.max_compression;
  o.adaptive = scene.time.adaptive;
  o.step_fraction = scene.time.step_fraction;
  return o;
}

RunControl build_control(const Scene& scene) {
  RunControl c;
  c.end_time = scene.time.end_ms * units::s_per_ms;
  c.sample_interval = scene.output.sample_interval_ms * units::s_per_ms;
  c.speed_window = scene.crack.speed_window_ms * units::s_per_ms;
  c.stop_tip_x = scene.stop.tip_reaches_x_cm;
  c.stop_tip_y = scene.stop.tip_reaches_y_cm;
  c.stop_delay = scene.stop.delay_ms * units::s_per_ms;
  c.max_energy_error = scene.time.max_energy_error;
  return c;
}

std::unique_ptr<CrackTracker> build_tracker(const Scene& scene, const Body& body) {
  const TriangularLattice& lat = body.lattice;
  double mouth_x = lat.origin_x, mouth_y = lat.origin_y, dir_x = 1.0, dir_y = 0.0;
  if (!scene.notches.empty()) {
    const NotchSpec& notch = scene.notches.front();
    mouth_x = notch.from_cm[0];
    mouth_y = notch.from_cm[1];
    dir_x = notch.to_cm[0] - notch.from_cm[0];
    dir_y = notch.to_cm[1] - notch.from_cm[1];
  }
  if (scene.crack.mouth_cm) std::tie(mouth_x, mouth_y) = std::pair((*scene.crack.mouth_cm)[0], (*scene.crack.mouth_cm)[1]);
  if (scene.crack.direction)
    std::tie(dir_x, dir_y) = std::pair((*scene.crack.direction)[0], (*scene.crack.direction)[1]);
  return std::make_unique<CrackTracker>(body, mouth_x, mouth_y, dir_x, dir_y, scene.crack.join);
}

}  // namespace hlpm
