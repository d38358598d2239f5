#include "scene/assemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "core/angular_springs.hpp"
#include "core/axial_bonds.hpp"
#include "core/calibration.hpp"
#include "core/overloaded.hpp"
#include "core/stable_step.hpp"
#include "core/units.hpp"
#include "scene/builders.hpp"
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
  const auto material_index = [&](const std::string& name) {
    int index = 0;
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
      if (scene.materials[i].name == name) index = static_cast<int>(i);
    return index;
  };
  for (const auto& r : scene.regions) {
    Region reg{r.x_cm[0], r.x_cm[1], r.y_cm[0], r.y_cm[1], material_index(r.material), r.hole, r.shape};
    if (r.shape == RegionShape::Circle)
      reg = Region::circle(r.center_cm[0], r.center_cm[1], r.radius_cm, material_index(r.material), r.hole);
    def.regions.push_back(reg);
  }
  // docs/model.md 1.1: the fields' circles after every region, so they cut through all.
  for (const HoleFieldSpec& f : scene.hole_fields)
    for (const Circle& c : f.placed)
      def.regions.push_back(Region::circle(c.x, c.y, c.radius, material_index(f.material), f.material.empty()));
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

// The axial bond slots of each pair of materials (lower index first), as members[d][k] = 1.
std::map<std::pair<int, int>, std::array<std::vector<std::uint8_t>, kDirections>> bond_groups(const Body& body) {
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
  return groups;
}

}  // namespace

Body build_scene_body(const Scene& scene) {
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
  return body;
}

Parts build_bonds(const Scene& scene, const Body& body) {
  // One effect per group, so each group streams only its own rows with its own law.
  const TriangularLattice& lat = body.lattice;
  Parts out;
  for (const auto& [pair, members] : bond_groups(body)) {
    const Material& a = body.materials[static_cast<std::size_t>(pair.first)];
    const Material& b = body.materials[static_cast<std::size_t>(pair.second)];
    const bool same = pair.first == pair.second;
    const BondLaw law = same ? a.law : BondLaw(interface_law(a, b, body.interface_override, lat.spacing));
    const std::string name = same ? std::string(a.law.bonds_effect()) + "(" + a.name + ")"
                                  : "interface_bonds(" + a.name + "|" + b.name + ")";
    const double min_mass = particle_mass(std::min(a.density, b.density), lat.spacing);
    // Scatter belongs to a material's own bonds; interface bonds keep their rule's strain.
    const BondScatter* scatter = same && a.scatter ? &*a.scatter : nullptr;
    out.effects.push_back({std::make_unique<AxialBonds>(name, lat, law, members, min_mass, scene.time.max_compression,
                                                        scatter, scene.time.precision),
                           same ? pair.first : kSpansParticleSets});
  }
  return out;
}

Parts build_angular_springs(const Scene& scene, const Body& body) {
  Parts out;
  for (std::size_t m = 0; m < body.materials.size(); ++m) {
    const Material& mat = body.materials[m];
    if (mat.angular_stiffness <= 0) continue;
    auto springs = std::make_unique<AngularSprings>("angular_springs(" + mat.name + ")", body, static_cast<int>(m),
                                                    mat.angular_stiffness, particle_mass(mat.density, body.lattice.spacing),
                                                    scene.time.max_compression);
    if (springs->spring_count() > 0) out.effects.push_back({std::move(springs), static_cast<int>(m)});
  }
  return out;
}

namespace {

// The parts of a run in the order they are added: effects of one phase keep that order
// (Simulation), and motions are indexed by it.
struct RunParts : Parts {
  // Appends the feature's parts; returns the index its first motion takes.
  std::size_t add(Parts&& p) {
    const std::size_t first = motions.size();
    for (PlacedEffect& e : p.effects) effects.push_back(std::move(e));
    for (PrescribedMotion& m : p.motions) motions.push_back(std::move(m));
    return first;
  }
};

std::optional<std::size_t> offset(std::optional<std::size_t> index, std::size_t first) {
  return index ? std::optional(first + *index) : std::nullopt;
}

}  // namespace

Assembly assemble(const Scene& scene) {
  Body body = build_scene_body(scene);
  RunParts run;
  // The axial bonds first; angular springs and contact read the bonds' break events of the
  // same evaluation. Then grips, supports and the load: the order of Simulation::motions(); then
  // the tractions.
  run.add(build_bonds(scene, body));
  run.add(build_angular_springs(scene, body));
  run.add(build_contact(scene, body));
  Grips grips = build_grips(scene, body);
  const std::size_t first_grip = run.add(std::move(grips.parts));
  Supports supports = build_supports(scene, body);
  const std::size_t first_support = run.add(std::move(supports.parts));
  Assembly out;
  if (std::optional<Load> load = build_load(scene, body, supports)) {
    load->setup.motion = run.add(std::move(load->parts));
    for (std::size_t h : supports.holds) load->setup.support_motions.push_back(first_support + h);
    out.load = std::move(load->setup);
  }
  run.add(build_indenter(scene, body));
  run.add(build_tractions(scene, body));
  run.add(build_damping(scene));

  for (const Material& mat : body.materials) out.material_names.push_back(mat.name);
  for (const PlacedEffect& e : run.effects) out.effect_names.push_back(e.effect->name());
  for (const PrescribedMotion& m : run.motions) out.effect_names.push_back("prescribed_motion(" + m.name() + ")");
  out.stable_time_step = stable_time_step(run.effects);
  const SimulationOptions options = build_step_options(scene, out.stable_time_step);
  out.tracker = build_tracker(scene, body);
  out.simulation =
      std::make_unique<Simulation>(std::move(body), std::move(run.effects), std::move(run.motions), options);
  set_initial_velocities(scene, *out.simulation, offset(grips.top, first_grip), offset(grips.bottom, first_grip));
  out.control = build_control(scene);
  return out;
}

}  // namespace hlpm
