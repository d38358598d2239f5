#include "scene/virtual_test.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "core/angular_springs.hpp"
#include "core/calibration.hpp"
#include "core/overloaded.hpp"
#include "core/units.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

namespace {

struct Reading {
  double stress = 0;  // dyn/cm^2, mean of the two edges' reactions over the cross-section
  double exx = 0, eyy = 0;
};

struct Patch {
  Assembly assembly;
  std::vector<std::size_t> interior;  // particles whose strains are fitted
  std::vector<double> x0, y0;
  double area = 0;  // cm^2: rows x row pitch x thickness r0
};

Patch build_patch(const Scene& base, const MaterialSpec& spec, const VirtualTestOptions& o, double edge_speed,
                  double damping) {
  Scene s;
  s.name = "virtual_test";
  s.source_path = base.source_path;
  s.lattice = base.lattice;
  s.materials = {spec};
  const double a = base.lattice.spacing_cm;
  RegionSpec r;
  r.material = spec.name;
  r.x_cm = {0.0, a * (o.columns - 1)};
  r.y_cm = {0.0, a * std::sqrt(3.0) / 2.0 * (o.rows - 1)};
  s.regions = {r};
  // The left and right edges pulled apart along x, y free.
  for (const Edge edge : {Edge::Left, Edge::Right}) {
    GripSpec g;
    g.edge = edge;
    g.hold_y = false;
    g.velocity_cm_s = {edge == Edge::Left ? -edge_speed : edge_speed, 0.0};
    s.grips.push_back(g);
  }
  s.damping.coefficient_per_s = damping;
  s.time.max_compression = 0.1;
  s.time.end_ms = 1e3;

  Patch p;
  p.assembly = assemble(s);
  State& st = p.assembly.simulation->state();
  const TriangularLattice& lat = p.assembly.simulation->body().lattice;
  p.x0 = st.x;
  p.y0 = st.y;
  const double xc = 0.5 * (lat.x(0, 0) + lat.x(lat.nx - 1, 0));
  const double half = 0.5 * (lat.x(lat.nx - 1, 0) - lat.x(0, 0));
  // Start in the linear profile the edges impose, so no start-up wave rings through the test.
  // The edge particles too: an odd row's edge particle sits r0/2 further in, and moving it with
  // the even rows' speed would stretch its bond 1.5 times the mean strain. A prescribed
  // component keeps the velocity it is given (its inverse mass is 0), so this sets its path.
  for (std::size_t k = 0; k < st.size(); ++k)
    if (st.mass[k] > 0) st.vx[k] = edge_speed * (st.x[k] - xc) / half;
  for (int j = 2; j < lat.ny - 2; ++j)
    for (int i = 0; i < lat.nx; ++i)
      if (std::abs(lat.x(i, j) - xc) <= 0.5 * half) p.interior.push_back(lat.index(i, j));
  p.area = lat.ny * lat.row_pitch() * a;
  return p;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : std::numeric_limits<double>::quiet_NaN();
}

Reading read(const Patch& p) {
  const Simulation& sim = *p.assembly.simulation;
  const State& s = sim.state();
  Reading r;
  const double left = sim.reaction(0)[0], right = sim.reaction(1)[0];
  r.stress = 0.5 * (right - left) / p.area;
  std::vector<double> X, Y, ux, uy;
  for (std::size_t k : p.interior) {
    X.push_back(p.x0[k]);
    Y.push_back(p.y0[k]);
    ux.push_back(s.x[k] - p.x0[k]);
    uy.push_back(s.y[k] - p.y0[k]);
  }
  r.exx = slope(X, ux);
  r.eyy = slope(Y, uy);
  return r;
}

// Runs until the edges have moved the patch to strain `strain_end` in `duration` seconds;
// calls on(reading) every few steps.
template <class On>
void drive(Patch& p, double duration, On&& on) {
  Simulation& sim = *p.assembly.simulation;
  const auto steps = static_cast<std::int64_t>(std::ceil(duration / sim.time_step()));
  const std::int64_t every = std::max<std::int64_t>(1, steps / 2000);
  for (std::int64_t k = 0; k <= steps; ++k) {
    sim.step(false);
    if (k % every == 0) on(read(p));
  }
}

}  // namespace

VirtualTestResult virtual_tension_test(const Scene& scene, const std::string& material,
                                       const std::optional<std::string>& calibration, const VirtualTestOptions& o) {
  const auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                               [&](const MaterialSpec& m) { return m.name == material; });
  if (it == scene.materials.end()) {
    std::string names;
    for (const auto& m : scene.materials) names += (names.empty() ? "\"" : ", \"") + m.name + "\"";
    throw SceneError(scene.source_path, 1, "material", "\"" + material + "\"", "one of the scene's materials: " + names);
  }
  MaterialSpec spec = *it;
  if (calibration)
    for (const auto& c : kCalibrationNames)
      if (*calibration == c.name) spec.calibration = c.value;
  MaterialSpec paper = spec;
  paper.calibration = Calibration::Paper;

  const double a = scene.lattice.spacing_cm;
  const Material nominal = material_from_spec(paper, a);
  const Material used = material_from_spec(spec, a);
  VirtualTestResult out;
  out.material = spec.name;
  out.calibration = option_name(kCalibrationNames, spec.calibration);
  out.columns = o.columns;
  out.rows = o.rows;
  out.nu_nominal = spec.poisson_ratio;
  // The nominal E and strength: what the scene gives, or (LJ) what its paper calibration makes.
  std::tie(out.E_nominal, out.strength_nominal) = visit_law(
      spec, nominal,
      Overloaded{[](const LennardJonesSpec&, const LennardJonesLaw& lj) {
                   return std::pair(lj.youngs_modulus(), lj.tensile_strength());
                 },
                 [](const LinearBrittleSpec& lb, const LinearBrittleLaw&) {
                   return std::pair(lb.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa,
                                    lb.tensile_strength_MPa * units::dyn_per_cm2_per_MPa);
                 },
                 [](const CohesiveSpec& c, const CohesiveLaw&) {
                   return std::pair(c.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa,
                                    c.tensile_strength_MPa * units::dyn_per_cm2_per_MPa);
                 }});
  const LatticeElasticity theory = lattice_elasticity(used.law.stiffness_at_rest(), used.angular_stiffness, a);
  out.E_lattice_theory = theory.youngs_modulus;
  out.nu_lattice_theory = theory.poisson_ratio;

  // Time scales of the patch: a wave's transit and its first axial mode.
  const double length = a * (o.columns - 1);
  const double wave_speed = std::sqrt(out.E_nominal / spec.density_g_cm3);
  const double transit = length / wave_speed;
  const double damping = 2.0 * std::numbers::pi * wave_speed / length;  // ~ critical for that mode

  {
    // Below the peak: a cohesive bond softens past its peak strain, which may lie below 1e-3.
    const double strain_end = std::min(1e-3, 0.5 * used.law.peak_strain());
    const double duration = o.elastic_transits * transit;
    Patch p = build_patch(scene, spec, o, 0.5 * strain_end * length / duration, damping);
    std::vector<double> stress, exx, eyy;
    drive(p, duration, [&](const Reading& r) {
      if (r.exx < 0.2 * strain_end || r.exx > strain_end) return;
      stress.push_back(r.stress);
      exx.push_back(r.exx);
      eyy.push_back(r.eyy);
    });
    out.E_measured = slope(exx, stress);
    out.nu_measured = -slope(exx, eyy);
  }
  {
    // To 1.6 times the strain of the peak force.
    const double peak_strain = used.law.peak_strain();
    const double duration = o.failure_transits * transit * 1.6;
    Patch p = build_patch(scene, spec, o, 0.5 * 1.6 * peak_strain * length / duration, damping);
    drive(p, duration, [&](const Reading& r) {
      if (r.stress > out.strength_measured) {
        out.strength_measured = r.stress;
        out.strain_at_peak = r.exx;
      }
    });
  }
  return out;
}

}  // namespace hlpm
