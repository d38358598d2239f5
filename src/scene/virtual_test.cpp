#include "scene/virtual_test.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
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

// A scene of the material alone in one rectangle at the base scene's spacing, run long enough
// for any test, its step allowing bonds down to 0.9 r0.
Scene single_region_scene(const Scene& base, const MaterialSpec& spec, const std::string& name,
                          std::array<double, 2> x_cm, std::array<double, 2> y_cm) {
  Scene s;
  s.name = name;
  s.source_path = base.source_path;
  s.lattice = base.lattice;
  s.materials = {spec};
  RegionSpec r;
  r.material = spec.name;
  r.x_cm = x_cm;
  r.y_cm = y_cm;
  s.regions = {r};
  s.time.max_compression = 0.1;
  s.time.end_ms = 1e3;
  return s;
}

Patch build_patch(const Scene& base, const MaterialSpec& spec, const VirtualTestOptions& o, double edge_speed,
                  double damping) {
  const double a = base.lattice.spacing_cm;
  Scene s = single_region_scene(base, spec, "virtual_test", {0.0, a * (o.columns - 1)},
                                {0.0, a * std::sqrt(3.0) / 2.0 * (o.rows - 1)});
  // The left and right edges pulled apart along x, y free.
  for (const Edge edge : {Edge::Left, Edge::Right}) {
    GripSpec g;
    g.edge = edge;
    g.hold_y = false;
    g.velocity_cm_s = {edge == Edge::Left ? -edge_speed : edge_speed, 0.0};
    s.grips.push_back(g);
  }
  s.damping.coefficient_per_s = damping;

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

// The scene's material of that name, with the calibration given (else its own).
MaterialSpec chosen_material(const Scene& scene, const std::string& material,
                             const std::optional<std::string>& calibration) {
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
  return spec;
}

}  // namespace

VirtualTestResult virtual_tension_test(const Scene& scene, const std::string& material,
                                       const std::optional<std::string>& calibration, const VirtualTestOptions& o) {
  const MaterialSpec spec = chosen_material(scene, material, calibration);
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
                 [](const LinearBrittleSpec& lb, const LinearBrittleLaw& law) {
                   // Given by G, its strength is E times the failure strain G gives at this r0.
                   const double E = lb.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa;
                   return std::pair(E, lb.tensile_strength_MPa ? *lb.tensile_strength_MPa * units::dyn_per_cm2_per_MPa
                                                               : E * (law.rt / law.r0 - 1.0));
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

namespace {

// The energy one bond of the law dissipates when it fails (docs/model.md 3.7's W): a linear or LJ
// bond what it holds at its break length, a cohesive bond its softening work.
double bond_failure_energy(const MaterialSpec& spec, const Material& made) {
  return visit_law(spec, made,
                   Overloaded{[](const LennardJonesSpec&, const LennardJonesLaw& lj) { return lj.energy(lj.necking_length()); },
                              [](const LinearBrittleSpec&, const LinearBrittleLaw& lb) { return lb.potential(lb.rt); },
                              [](const CohesiveSpec&, const CohesiveLaw& c) { return c.dissipated(c.ultimate_strain); }});
}

// The strip: its scene (the material, one region, the notch, both grips, damping, the initial
// profile) at the loading speed given.
Scene fracture_strip(const Scene& base, const MaterialSpec& spec, const VirtualFractureOptions& o, double grip_speed,
                     double damping) {
  const double a = base.lattice.spacing_cm;
  const double pitch = a * std::sqrt(3.0) / 2.0;
  // Every row holds `columns` particles.
  Scene s = single_region_scene(base, spec, "virtual_fracture_test", {0.0, a * (o.columns - 0.5)},
                                {0.0, pitch * (o.rows - 1)});
  NotchSpec n;
  const double y = (o.rows / 2 - 0.5) * pitch;
  n.from_cm = {-a, y};
  n.to_cm = {a * std::round(o.notch_fraction * o.columns), y};
  s.notches = {n};
  for (const Edge edge : {Edge::Top, Edge::Bottom}) {
    GripSpec g;
    g.edge = edge;
    g.velocity_cm_s = {0.0, edge == Edge::Top ? grip_speed : -grip_speed};
    s.grips.push_back(g);
  }
  s.initial.velocity_profile = true;
  s.damping.coefficient_per_s = damping;
  return s;
}

// Across the crack line: the bond joins rows below and below + 1.
bool across_line(const TriangularLattice& lat, std::uint32_t slot, int below) {
  const auto ends = lat.bond_ends(slot);
  const int j0 = lat.column_row(ends[0])[1], j1 = lat.column_row(ends[1])[1];
  return std::min(j0, j1) == below && std::max(j0, j1) == below + 1;
}

}  // namespace

VirtualFractureResult virtual_fracture_test(const Scene& scene, const std::string& material,
                                            const std::optional<std::string>& calibration,
                                            const VirtualFractureOptions& o) {
  const MaterialSpec spec = chosen_material(scene, material, calibration);
  const double a = scene.lattice.spacing_cm;
  const Material used = material_from_spec(spec, a);
  const double pitch = a * std::sqrt(3.0) / 2.0;
  const double height = pitch * (o.rows - 1);
  const double wave_speed = std::sqrt(used.law.stiffness_at_rest() / a / spec.density_g_cm3);
  // The grips reach the law's failure strain in `transits` wave transits across the height.
  // The damping, o.damping times critical for the first mode across the height, takes up what
  // the crack releases beyond what its bonds hold (a crack between fixed grips runs once it
  // starts), so that the bonds break near their failure length.
  const double duration = o.transits * height / wave_speed;
  const double opening = used.law.break_length() - a;
  const double grip_speed = 0.5 * opening / a * height / duration;
  const double mode = std::numbers::pi * wave_speed / height;
  const Scene strip = fracture_strip(scene, spec, o, grip_speed, o.damping * 2.0 * mode);
  Assembly assembly = assemble(strip);
  Simulation& sim = *assembly.simulation;
  const TriangularLattice& lat = sim.body().lattice;

  VirtualFractureResult out;
  out.columns = o.columns;
  out.rows = o.rows;
  // The crack's row gap lies between rows below and below + 1; the ligament runs from the notch's
  // tip to the end of the body's cells, half a spacing past the last particle of the upper row.
  const int below = o.rows / 2 - 1;
  const double tip_x = strip.notches.front().to_cm[0];
  out.ligament_cm = lat.x(lat.nx - 1, below + 1) + 0.5 * a - tip_x;
  out.nominal = lattice_fracture_energy(bond_failure_energy(spec, used), a);
  std::size_t across = 0;  // the intact bonds across the gap at the start
  for (int d = 1; d < kDirections; ++d)
    for (std::size_t k = 0; k < lat.size(); ++k)
      if (sim.body().bond[d][k] && lat.column_row(k)[1] == below) ++across;

  // Loaded to 1.2 times the failure strain at most (the last bond, at the strip's right end,
  // breaks at the failure strain itself); once the ligament is cut, 5 damping times more let
  // the halves come to rest.
  const auto steps = static_cast<std::int64_t>(std::ceil(1.2 * duration / sim.time_step()));
  const auto rest = static_cast<std::int64_t>(std::ceil(5.0 / (o.damping * mode) / sim.time_step()));
  std::int64_t settle = -1;
  for (std::int64_t k = 0; k <= steps && settle != 0; ++k) {
    sim.step(k == 0);
    for (const BreakEvent& b : sim.last_breaks()) {
      if (across_line(lat, b.slot, below)) ++out.broken_bonds;
      else ++out.broken_off_line;
      out.largest_break_energy = std::max(out.largest_break_energy, b.energy);
      if (out.first_break_energy == 0) out.first_break_energy = b.energy;
    }
    if (settle < 0 && out.broken_bonds == across) settle = rest;
    if (settle > 0) --settle;
  }
  out.bonds_across = across;
  out.separated = out.broken_bonds == across;
  sim.step(true);
  const EnergyReading& e = sim.energy();
  const double area = out.ligament_cm * a;
  out.released = e.released / area;
  out.work_of_fracture = (e.external_work + e.initial - e.potential - e.kinetic) / area;
  out.largest_break_energy /= bond_failure_energy(spec, used);
  out.first_break_energy /= bond_failure_energy(spec, used);
  return out;
}

}  // namespace hlpm
