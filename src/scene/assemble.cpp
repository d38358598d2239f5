#include "scene/assemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/angular_springs.hpp"
#include "core/axial_bonds.hpp"
#include "core/calibration.hpp"
#include "core/contact.hpp"
#include "core/damping.hpp"
#include "core/overloaded.hpp"
#include "core/rigid_tools.hpp"
#include "core/stable_step.hpp"
#include "core/units.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

Material material_from_spec(const MaterialSpec& spec, double spacing_cm) {
  Material m;
  m.name = spec.name;
  m.density = spec.density_g_cm3;
  m.poisson_ratio = spec.poisson_ratio;
  // docs/model.md 3.3: "lattice-exact" calibrates the bonds with a scaled modulus and keeps the
  // failure strains; a material given by G keeps its G (its nominal E is what G gives).
  const bool exact = spec.calibration == Calibration::LatticeExact;
  const double E_nominal = std::visit(
      Overloaded{
          [&](const LennardJonesSpec& lj) {
            const double E = lj.youngs_modulus_GPa ? *lj.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa
                                                   : lennard_jones_from_G(lj.p, lj.q, spacing_cm, *lj.G).youngs_modulus();
            const double E_bond = exact ? lattice_exact_bond_modulus(E, spec.poisson_ratio) : E;
            m.law = lj.G && !exact ? lennard_jones_from_G(lj.p, lj.q, spacing_cm, *lj.G)
                                   : lennard_jones_from_modulus(lj.p, lj.q, spacing_cm, E_bond);
            return E;
          },
          [&](const LinearBrittleSpec& lb) {
            // docs/model.md 3.2: the failure strain is sigma_TS/E, or the strain at which a bond
            // holds its share of G (3.7's W) at the bonds' own stiffness, whatever the calibration.
            const double E = lb.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa;
            const double E_bond = exact ? lattice_exact_bond_modulus(E, spec.poisson_ratio) : E;
            const double scale = E_bond / E;
            const double bond_strength =
                lb.tensile_strength_MPa
                    ? *lb.tensile_strength_MPa * units::dyn_per_cm2_per_MPa * scale
                    : E_bond * linear_brittle_failure_strain(
                                   E_bond * spacing_cm, spacing_cm,
                                   bond_fracture_energy(*lb.fracture_energy_J_m2 * units::erg_per_cm2_per_J_per_m2,
                                                        spacing_cm));
            m.law = linear_brittle_from_modulus(spacing_cm, E_bond, bond_strength,
                                                lb.compressive_strength_MPa * units::dyn_per_cm2_per_MPa * scale);
            return E;
          },
          [&](const CohesiveSpec& c) {
            // docs/model.md 3.7: the strains as for the linear law; the bond's share of G_F
            // whatever the calibration.
            const double E = c.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa;
            const double E_bond = exact ? lattice_exact_bond_modulus(E, spec.poisson_ratio) : E;
            const double scale = E_bond / E;
            const double W = bond_fracture_energy(c.fracture_energy_J_m2 * units::erg_per_cm2_per_J_per_m2, spacing_cm);
            m.law = cohesive_from_modulus(spacing_cm, E_bond, c.tensile_strength_MPa * units::dyn_per_cm2_per_MPa * scale,
                                          c.compressive_strength_MPa * units::dyn_per_cm2_per_MPa * scale, W);
            return E;
          }},
      spec.law);
  if (spec.disorder) {
    BondScatter sc;
    sc.kind = spec.disorder->distribution == "normal" ? BondScatter::Kind::Normal : BondScatter::Kind::Weibull;
    sc.weibull_modulus = spec.disorder->weibull_modulus;
    sc.cov = spec.disorder->cov;
    sc.seed = static_cast<std::uint64_t>(spec.disorder->seed);
    m.scatter = sc;
  }
  m.angular_stiffness = angular_spring_stiffness(E_nominal, spec.poisson_ratio, spacing_cm);
  // Round-off in nu = 1/3 must not create springs of stiffness 1e-17 E r0^2.
  if (m.angular_stiffness < 1e-9 * E_nominal * spacing_cm * spacing_cm) m.angular_stiffness = 0;
  return m;
}

BodyDefinition body_definition(const Scene& scene) {
  BodyDefinition def;
  def.spacing = scene.lattice.spacing_cm;
  for (const auto& m : scene.materials) def.materials.push_back(material_from_spec(m, def.spacing));
  for (const auto& r : scene.regions) {
    Region reg;
    reg.x_min = r.x_cm[0];
    reg.x_max = r.x_cm[1];
    reg.y_min = r.y_cm[0];
    reg.y_max = r.y_cm[1];
    reg.hole = r.hole;
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
      if (scene.materials[i].name == r.material) reg.material = static_cast<int>(i);
    def.regions.push_back(reg);
  }
  for (const auto& n : scene.notches) def.notches.push_back({n.from_cm[0], n.from_cm[1], n.to_cm[0], n.to_cm[1]});
  def.interface_override = {scene.interface.stiffness_dyn_per_cm, scene.interface.failure_strain};
  return def;
}

namespace {

// docs/model.md 3.4: an interface bond is linear elastic-brittle, two half-bonds in series. The
// halves carry one force, so the bond fails when that force reaches the weaker half's failure
// force, in tension F* = min(F_A*, F_B*) (a linear half at S eps r0, an LJ half at its peak
// F(rd)) and in compression likewise among the halves that crush (an LJ half never does); the
// failure lengths follow from the series stiffness. The scene may override the stiffness and
// the tensile failure strain.
LinearBrittleLaw interface_law(const Material& a, const Material& b, const InterfaceOverride& o, double r0) {
  const double sa = a.law.stiffness_at_rest(), sb = b.law.stiffness_at_rest();
  LinearBrittleLaw law;
  law.r0 = r0;
  law.S0 = o.stiffness > 0 ? o.stiffness : 2.0 * sa * sb / (sa + sb);
  // The tensile failure force of a half is its law's peak (a cohesive half softens past it).
  auto tension_failure_force = [](const Material& m) { return std::abs(m.law.force(m.law.peak_length())); };
  const double tension = std::min(tension_failure_force(a), tension_failure_force(b));
  law.rt = o.failure_strain > 0 ? r0 * (1.0 + o.failure_strain) : r0 + tension / law.S0;
  double compression = std::numeric_limits<double>::infinity();
  for (const Material* m : {&a, &b})
    if (const double rc = m->law.compression_break_length(); rc > 0)
      compression = std::min(compression, std::abs(m->law.force(rc)));
  law.rc = std::isfinite(compression) ? std::max(0.0, r0 - compression / law.S0) : 0.0;
  return law;
}

// The particles of one edge: the top (bottom) row holding any particle, or the first (last)
// particle of each row.
std::vector<std::uint32_t> edge_particles(const Body& body, Edge edge) {
  const TriangularLattice& lat = body.lattice;
  std::vector<std::uint32_t> out;
  auto row_has = [&](int j) {
    for (int i = 0; i < lat.nx; ++i)
      if (body.present(lat.index(i, j))) return true;
    return false;
  };
  if (edge == Edge::Top || edge == Edge::Bottom) {
    int j = edge == Edge::Top ? lat.ny - 1 : 0;
    const int step = edge == Edge::Top ? -1 : 1;
    while (j >= 0 && j < lat.ny && !row_has(j)) j += step;
    for (int i = 0; i < lat.nx; ++i)
      if (j >= 0 && j < lat.ny && body.present(lat.index(i, j))) out.push_back(static_cast<std::uint32_t>(lat.index(i, j)));
  } else {
    for (int j = 0; j < lat.ny; ++j) {
      for (int t = 0; t < lat.nx; ++t) {
        const int i = edge == Edge::Left ? t : lat.nx - 1 - t;
        if (body.present(lat.index(i, j))) {
          out.push_back(static_cast<std::uint32_t>(lat.index(i, j)));
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace

Assembly assemble(const Scene& scene) {
  const BodyDefinition def = body_definition(scene);
  const std::size_t bytes = estimate_memory_bytes(def);
  constexpr std::size_t kMaxBytes = std::size_t{16} << 30;  // of this machine's 24 GiB
  if (bytes > kMaxBytes) {
    std::ostringstream s;
    s << "about " << static_cast<double>(bytes) / (1 << 30) << " GiB";
    throw SceneError(scene.source_path, scene.lattice.line, "lattice.spacing_cm", s.str(),
                     "a lattice that fits in 16 GiB (coarser spacing or a smaller body)");
  }
  Body body = build_body(def);
  if (body.particle_count == 0) throw SceneError(scene.source_path, 1, "region", "(empty)", "a body with particles");

  // Axial bonds grouped by the materials they join: one effect per group, so each group
  // streams only its own rows with its own law.
  const TriangularLattice& lat = body.lattice;
  const std::size_t n = lat.size();
  std::map<std::pair<int, int>, std::array<std::vector<std::uint8_t>, kDirections>> groups;
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    for (int j = 0; j < lat.last_row(dir); ++j) {
      const auto [first, last] = lat.valid_columns(dir, j);
      for (int i = first; i < last; ++i) {
        const std::size_t k = lat.index(i, j);
        if (!body.bond[d][k]) continue;
        const std::size_t kp = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + lat.partner_offset(dir, j));
        const int a = std::min(body.material[k], body.material[kp]);
        const int b = std::max(body.material[k], body.material[kp]);
        auto& members = groups[{a, b}];
        if (members[0].empty())
          for (auto& m : members) m.assign(n, 0);
        members[d][k] = 1;
      }
    }
  }

  std::vector<std::unique_ptr<Effect>> effects;
  std::vector<int> particle_sets;  // per effect: the material whose particles alone it touches, -1: several
  for (const auto& [pair, members] : groups) {
    const Material& a = body.materials[static_cast<std::size_t>(pair.first)];
    const Material& b = body.materials[static_cast<std::size_t>(pair.second)];
    const bool same = pair.first == pair.second;
    const BondLaw law = same ? a.law : BondLaw(interface_law(a, b, body.interface_override, lat.spacing));
    const std::string name = same ? std::string(a.law.bonds_effect()) + "(" + a.name + ")"
                                  : "interface_bonds(" + a.name + "|" + b.name + ")";
    const double min_mass = particle_mass(std::min(a.density, b.density), lat.spacing);
    // Scatter belongs to a material's own bonds; interface bonds keep their rule's strain.
    const BondScatter* scatter = same && a.scatter ? &*a.scatter : nullptr;
    effects.push_back(
        std::make_unique<AxialBonds>(name, lat, law, members, min_mass, scene.time.max_compression, scatter,
                                     scene.time.precision));
    particle_sets.push_back(same ? pair.first : -1);
  }

  // Angular springs (docs/model.md 3.3) and contact (docs/model.md 3.5) come after the axial bonds: they read the
  // bonds' break events of the same evaluation. Neither exists unless a material or the scene asks.
  for (std::size_t m = 0; m < body.materials.size(); ++m) {
    const Material& mat = body.materials[m];
    if (mat.angular_stiffness <= 0) continue;
    auto springs = std::make_unique<AngularSprings>("angular_springs(" + mat.name + ")", body, static_cast<int>(m),
                                                    mat.angular_stiffness, particle_mass(mat.density, lat.spacing),
                                                    scene.time.max_compression);
    if (springs->spring_count() == 0) continue;
    effects.push_back(std::move(springs));
    particle_sets.push_back(static_cast<int>(m));
  }
  if (scene.contact.enabled) {
    double lightest = std::numeric_limits<double>::max();
    for (const Material& mat : body.materials) lightest = std::min(lightest, particle_mass(mat.density, lat.spacing));
    effects.push_back(std::make_unique<Contact>(body, scene.contact.stiffness_dyn_per_cm, scene.contact.skin, lightest));
    particle_sets.push_back(-1);
  }

  // Grips, then supports, then the load: the order of Simulation::motions().
  std::vector<PrescribedMotion> motions;
  std::optional<std::size_t> top_grip, bottom_grip;
  for (const GripSpec& g : scene.grips) {
    if (g.edge == Edge::Top) top_grip = motions.size();
    if (g.edge == Edge::Bottom) bottom_grip = motions.size();
    motions.emplace_back(std::string("grip_") + edge_name(g.edge), edge_particles(body, g.edge), true, g.hold_y,
                         ConstantVelocity{g.velocity_cm_s[0], g.velocity_cm_s[1]});
  }

  // The particles of a patch: its edge's, with x in x_cm when given.
  auto patch_particles = [&](Edge edge, const std::optional<std::array<double, 2>>& x_cm, long line,
                             const char* table) {
    std::vector<std::uint32_t> particles;
    for (std::uint32_t k : edge_particles(body, edge)) {
      const double x = lat.position(k)[0];
      const double tol = 1e-6 * lat.spacing;
      if (!x_cm || (x >= (*x_cm)[0] - tol && x <= (*x_cm)[1] + tol)) particles.push_back(k);
    }
    if (particles.empty()) {
      std::ostringstream v;
      if (x_cm) v << "[" << (*x_cm)[0] << ", " << (*x_cm)[1] << "]";
      throw SceneError(scene.source_path, line, std::string(table) + ".x_cm", v.str(),
                       std::string("a range holding at least one particle of the ") + edge_name(edge) + " edge");
    }
    return particles;
  };
  Assembly out;
  std::vector<std::size_t> support_motions;
  std::vector<RigidTool> tools;
  for (std::size_t i = 0; i < scene.supports.size(); ++i) {
    const SupportSpec& sp = scene.supports[i];
    const std::string name = "support_" + std::string(edge_name(sp.edge)) + "_" + std::to_string(i);
    if (sp.kind == SupportKind::Hold) {
      support_motions.push_back(motions.size());
      motions.emplace_back(name, patch_particles(sp.edge, sp.x_cm, sp.line, "support"), false, true,
                           ConstantVelocity{0, 0});
      continue;
    }
    // A rigid tool under (over) the edge's row, touching its particles' discs (radius r0/2) at rest.
    const std::vector<std::uint32_t> row = edge_particles(body, sp.edge);
    const double row_y = lat.position(row.front())[1];
    RigidTool t;
    t.name = name;
    t.radius = sp.kind == SupportKind::Roller ? sp.radius_cm : (sp.radius_cm > 0 ? sp.radius_cm : lat.spacing);
    if (sp.kind == SupportKind::Roller) t.x_left = t.x_right = sp.center_x_cm;
    else std::tie(t.x_left, t.x_right) = std::pair((*sp.x_cm)[0], (*sp.x_cm)[1]);
    const double side = sp.edge == Edge::Bottom ? -1.0 : 1.0;
    t.y = row_y + side * (0.5 * lat.spacing + t.radius);
    t.candidates = tool_candidates(body, t.x_left, t.x_right, t.y, t.radius, 3.0 * lat.spacing);
    bool touches = false;
    for (std::uint32_t k : row) {
      const double x = lat.position(k)[0];
      touches = touches || std::abs(x - std::clamp(x, t.x_left, t.x_right)) <= 0.5 * lat.spacing + 1e-9;
    }
    if (!touches) {
      std::ostringstream v;
      if (sp.kind == SupportKind::Roller) v << sp.center_x_cm;
      else v << "[" << t.x_left << ", " << t.x_right << "]";
      throw SceneError(scene.source_path, sp.line,
                       sp.kind == SupportKind::Roller ? "support.center_x_cm" : "support.x_cm", v.str(),
                       std::string("a position over the particles of the ") + edge_name(sp.edge) + " edge");
    }
    double stiffest = 0;
    for (std::uint32_t k : t.candidates)
      stiffest = std::max(stiffest, body.materials[static_cast<std::size_t>(body.material[k])].law.stiffness_at_rest());
    t.stiffness = sp.stiffness_dyn_per_cm > 0 ? sp.stiffness_dyn_per_cm : stiffest;
    tools.push_back(std::move(t));
  }
  if (!tools.empty()) {
    double lightest = std::numeric_limits<double>::max();
    for (const Material& mat : body.materials) lightest = std::min(lightest, particle_mass(mat.density, lat.spacing));
    effects.push_back(std::make_unique<RigidTools>(std::move(tools), 0.5 * lat.spacing, lightest));
    particle_sets.push_back(-1);
  }
  if (scene.load) {
    const LoadSpec& ld = *scene.load;
    std::vector<std::uint32_t> particles = patch_particles(ld.edge, ld.x_cm, ld.line, "load");
    out.load = LoadSetup{};
    out.load->motion = motions.size();
    out.load->support_motions = support_motions;
    out.load->filter_window = scene.output.load_filter_ms * units::s_per_ms;
    const std::vector<std::uint32_t> bottom_row = edge_particles(body, Edge::Bottom);
    auto bottom_nearest = [&](double x) {
      std::uint32_t best_k = bottom_row.front();
      double best_dx = std::numeric_limits<double>::max();
      for (std::uint32_t k : bottom_row) {
        const double dx = std::abs(lat.position(k)[0] - x);
        if (dx < best_dx) best_dx = dx, best_k = k;
      }
      return best_k;
    };
    for (std::size_t m : support_motions) {
      double cx = 0;
      for (std::uint32_t k : motions[m].particles())
        cx += lat.position(k)[0];
      out.load->support_particles.push_back(bottom_nearest(cx / static_cast<double>(motions[m].particles().size())));
    }
    for (const SupportSpec& sp : scene.supports) {
      if (sp.kind == SupportKind::Roller) out.load->support_particles.push_back(bottom_nearest(sp.center_x_cm));
      if (sp.kind == SupportKind::Platen) out.load->support_particles.push_back(bottom_nearest(0.5 * ((*sp.x_cm)[0] + (*sp.x_cm)[1])));
    }
    const double speed = std::hypot(ld.velocity_cm_s[0], ld.velocity_cm_s[1]);
    out.load->direction = {ld.velocity_cm_s[0] / speed, ld.velocity_cm_s[1] / speed};
    // The deflection is read at the bottom-surface particle nearest the load's mean x.
    double centre = 0;
    for (std::uint32_t k : particles) centre += lat.position(k)[0];
    centre /= static_cast<double>(particles.size());
    double best = std::numeric_limits<double>::max();
    for (std::uint32_t k : edge_particles(body, Edge::Bottom)) {
      const double dx = std::abs(lat.position(k)[0] - centre);
      if (dx < best) {
        best = dx;
        out.load->bottom_particle = k;
      }
    }
    const MotionProfile profile =
        ld.ramp_ms > 0 ? MotionProfile(RampedVelocity{ld.velocity_cm_s[0], ld.velocity_cm_s[1], ld.ramp_ms * units::s_per_ms})
                       : MotionProfile(ConstantVelocity{ld.velocity_cm_s[0], ld.velocity_cm_s[1]});
    motions.emplace_back("load", std::move(particles), ld.hold_x, true, profile);
  }
  for (const Material& mat : body.materials) out.material_names.push_back(mat.name);

  out.stable_time_step = stable_time_step(effects, particle_sets);
  SimulationOptions simulation_options;
  simulation_options.time_step = scene.time.step_fraction * out.stable_time_step;
  simulation_options.max_compression = scene.time.max_compression;
  simulation_options.adaptive = scene.time.adaptive;
  simulation_options.step_fraction = scene.time.step_fraction;
  simulation_options.particle_sets = particle_sets;
  if (scene.damping.coefficient_per_s > 0) effects.push_back(std::make_unique<Damping>(scene.damping.coefficient_per_s));
  for (const auto& e : effects) out.effect_names.push_back(e->name());
  for (const auto& m : motions) out.effect_names.push_back("prescribed_motion(" + m.name() + ")");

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
  out.tracker = std::make_unique<CrackTracker>(body, mouth_x, mouth_y, dir_x, dir_y, scene.crack.join);

  out.simulation = std::make_unique<Simulation>(std::move(body), std::move(effects), std::move(motions),
                                                simulation_options);

  // Choice (docs/model.md 4): optionally start the interior with the grips' linear velocity profile.
  if (scene.initial.velocity_profile) {
    if (!top_grip || !bottom_grip)
      throw SceneError(scene.source_path, 1, "initial.velocity_profile", "true", "needs a top and a bottom grip");
    const PrescribedMotion& top = out.simulation->motions()[*top_grip];
    const PrescribedMotion& bottom = out.simulation->motions()[*bottom_grip];
    State& s = out.simulation->state();
    const double y0 = s.y[bottom.particles().front()], y1 = s.y[top.particles().front()];
    const auto v0 = bottom.velocity(s.time), v1 = top.velocity(s.time);
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s.inv_mass_y[k] == 0) continue;
      const double w = (s.y[k] - y0) / (y1 - y0);
      s.vx[k] = v0[0] + w * (v1[0] - v0[0]);
      s.vy[k] = v0[1] + w * (v1[1] - v0[1]);
    }
  }

  out.control.end_time = scene.time.end_ms * units::s_per_ms;
  out.control.sample_interval = scene.output.sample_interval_ms * units::s_per_ms;
  out.control.speed_window = scene.crack.speed_window_ms * units::s_per_ms;
  out.control.stop_tip_x = scene.stop.tip_reaches_x_cm;
  out.control.stop_tip_y = scene.stop.tip_reaches_y_cm;
  out.control.stop_delay = scene.stop.delay_ms * units::s_per_ms;
  out.control.max_energy_error = scene.time.max_energy_error;
  return out;
}

}  // namespace hlpm
