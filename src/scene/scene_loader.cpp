#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/units.hpp"
#include "scene/assemble.hpp"
#include "scene/toml_reader.hpp"

namespace hlpm {

std::optional<double> MaterialSpec::youngs_modulus_GPa() const {
  return std::visit([](const auto& spec) -> std::optional<double> { return spec.youngs_modulus_GPa; }, law);
}

namespace {

constexpr double kBig = 1e6;  // cm, ms: far beyond any scene this runner is for

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string show(const std::array<double, 2>& v) {
  std::ostringstream s;
  s << '[' << v[0] << ", " << v[1] << ']';
  return s.str();
}

// The body's bounding box of its non-hole regions, cm: what notches must lie in.
struct Extent {
  double x0 = kBig, x1 = -kBig, y0 = kBig, y1 = -kBig;
};

// Each reader takes one table and returns its spec, with the spec's own initialisers as the
// defaults of every key it does not find; a reader that needs another table's values (a
// material's name, the body's extent, the run's end) takes them as arguments.

LatticeSpec read_lattice(TableReader t) {
  LatticeSpec l;
  l.spacing_cm = t.required_number("spacing_cm", open_closed(0, 100));
  l.line = t.line_of("spacing_cm");
  t.finish();
  return l;
}

// Each law's keys, read into its spec (the `law` key has chosen it); the material's other keys
// and the lattice spacing are read already, for a law whose limits depend on them.
void read_law_keys(TableReader& t, LennardJonesSpec& lj, const MaterialSpec&, double) {
  lj.p = t.required_number("p", closed(1, 64));
  lj.q = t.required_number("q", closed(1, 128));
  if (lj.q <= lj.p) t.fail("q", show(lj.q), "must exceed p = " + show(lj.p) + " (q > p >= 1)");
  lj.youngs_modulus_GPa = t.optional_number("youngs_modulus_GPa", open_closed(0, 1e4));
  lj.G = t.optional_number("G", positive());
  if (lj.youngs_modulus_GPa.has_value() == lj.G.has_value())
    t.fail(lj.youngs_modulus_GPa ? "G" : "youngs_modulus_GPa", lj.G ? "(both given)" : "(missing)",
           "exactly one of youngs_modulus_GPa and G");
}

// E and the strengths of the linear and the cohesive law (the cohesive law's G_F; the linear law's
// G, which may stand for its tensile strength).
template <class Spec>
void read_modulus_and_strengths(TableReader& t, Spec& s) {
  s.youngs_modulus_GPa = t.required_number("youngs_modulus_GPa", open_closed(0, 1e4));
  if constexpr (std::is_same_v<Spec, CohesiveSpec>) {
    s.tensile_strength_MPa = t.required_number("tensile_strength_MPa", open_closed(0, 1e6));
    s.fracture_energy_J_m2 = t.required_number("fracture_energy_J_m2", open_closed(0, 1e9));
  } else {
    s.tensile_strength_MPa = t.optional_number("tensile_strength_MPa", open_closed(0, 1e6));
    s.fracture_energy_J_m2 = t.optional_number("fracture_energy_J_m2", open_closed(0, 1e9));
  }
  s.compressive_strength_MPa = t.number("compressive_strength_MPa", s.compressive_strength_MPa, closed(0, 1e6));
  const std::optional<double> strength = s.tensile_strength_MPa;
  if (strength && *strength * 1e-3 >= s.youngs_modulus_GPa)
    t.fail("tensile_strength_MPa", show(*strength), "below youngs_modulus_GPa (failure strain < 1)");
  if (s.compressive_strength_MPa * 1e-3 >= s.youngs_modulus_GPa)
    t.fail("compressive_strength_MPa", show(s.compressive_strength_MPa),
           "below youngs_modulus_GPa (failure strain < 1)");
}

// docs/model.md 3.2: a linear bond has one failure strain, from sigma_TS or from G; the two would
// agree only at the spacing r0 = E G / sigma_TS^2, so exactly one is given.
void read_law_keys(TableReader& t, LinearBrittleSpec& lb, const MaterialSpec& material, double spacing_cm) {
  read_modulus_and_strengths(t, lb);
  if (lb.tensile_strength_MPa && lb.fracture_energy_J_m2) {
    const double E = lb.youngs_modulus_GPa * units::dyn_per_cm2_per_GPa;
    const double sigma = *lb.tensile_strength_MPa * units::dyn_per_cm2_per_MPa;
    t.fail("fracture_energy_J_m2", "(with tensile_strength_MPa)",
           "exactly one of tensile_strength_MPa and fracture_energy_J_m2 (a linear bond has one failure strain; the two "
           "agree only at lattice.spacing_cm = E G / sigma_TS^2 = " +
               show(E * *lb.fracture_energy_J_m2 * units::erg_per_cm2_per_J_per_m2 / (sigma * sigma)) + ")");
  }
  if (!lb.tensile_strength_MPa && !lb.fracture_energy_J_m2)
    t.fail("tensile_strength_MPa", "(missing)", "exactly one of tensile_strength_MPa and fracture_energy_J_m2");
  if (!lb.fracture_energy_J_m2) return;
  // The failure strain sqrt(G / (E r0)) grows as sqrt(G): below 1 for G below G / strain^2.
  MaterialSpec made = material;
  made.law = lb;
  const LinearBrittleLaw law = material_from_spec(made, spacing_cm).law.get<LinearBrittleLaw>();
  const double strain = law.rt / law.r0 - 1.0;
  if (!(strain < 1.0))
    t.fail("fracture_energy_J_m2", show(*lb.fracture_energy_J_m2),
           "(0, " + show(*lb.fracture_energy_J_m2 / (strain * strain)) + ") at lattice.spacing_cm = " + show(spacing_cm) +
               " (a failure strain sqrt(G / (E r0)) below 1)");
}

void read_law_keys(TableReader& t, CohesiveSpec& c, const MaterialSpec& material, double spacing_cm) {
  read_modulus_and_strengths(t, c);
  // docs/model.md 3.7: at this spacing the softening branch must exist (ultimate strain above
  // the peak strain) and end before the bond doubles its length. The ultimate strain is
  // proportional to G_F, so the bounds on G_F follow from one calibration.
  MaterialSpec made = material;
  made.law = c;
  const CohesiveLaw law = material_from_spec(made, spacing_cm).law.get<CohesiveLaw>();
  const double per_J_m2 = law.ultimate_strain / c.fracture_energy_J_m2;
  if (!(law.ultimate_strain > law.peak_strain) || !(law.ultimate_strain < 1.0))
    t.fail("fracture_energy_J_m2", show(c.fracture_energy_J_m2),
           "(" + show(law.peak_strain / per_J_m2) + ", " + show(1.0 / per_J_m2) + ") at lattice.spacing_cm = " +
               show(spacing_cm) + " (an ultimate strain above the peak strain sigma_TS/E and below 1)");
}

// The names the `law` key accepts, in LawSpec's order; the first is the default.
template <class... Spec>
std::vector<std::string> kinds_of(std::variant<Spec...>*) {
  return {Spec::Law::kind...};
}
const std::vector<std::string>& law_names() {
  static const std::vector<std::string> names = kinds_of(static_cast<LawSpec*>(nullptr));
  return names;
}

// The alternative of LawSpec that `name` names, its keys read from t.
template <class... Spec>
LawSpec read_law(TableReader& t, const std::string& name, const MaterialSpec& material, double spacing_cm,
                 std::variant<Spec...>*) {
  LawSpec law;
  const auto read = [&](auto spec) {
    read_law_keys(t, spec, material, spacing_cm);
    law = spec;
    return true;
  };
  ((name == Spec::Law::kind && read(Spec{})) || ...);
  return law;
}

DisorderSpec read_disorder(TableReader t) {
  DisorderSpec d;
  d.distribution = t.required_string("distribution", {"weibull", "normal"});
  if (d.distribution == "weibull") d.weibull_modulus = t.required_number("modulus", closed(1, 1000));
  else d.cov = t.required_number("cov", open_closed(0, 1));
  d.seed = t.number("seed", d.seed, closed(0, 9007199254740992.0));
  if (d.seed != std::floor(d.seed)) t.fail("seed", show(d.seed), "a whole number in [0, 2^53]");
  t.finish();
  return d;
}

MaterialSpec read_material(TableReader& t, double spacing_cm) {
  MaterialSpec m;
  m.name = t.required_string("name");
  const std::string law = t.string("law", law_names().front(), law_names());
  m.density_g_cm3 = t.required_number("density_g_cm3", open_closed(0, 1e3));
  // nu <= 1/3 keeps the angular-spring stiffness S_phi >= 0 (docs/model.md 3.3).
  m.poisson_ratio = t.number("poisson_ratio", m.poisson_ratio, {-1.0, 1.0 / 3.0 + 1e-12, true, false});
  m.calibration = t.choice("calibration", m.calibration, kCalibrationNames);
  m.law = read_law(t, law, m, spacing_cm, static_cast<LawSpec*>(nullptr));
  if (t.has("disorder")) m.disorder = read_disorder(t.table("disorder"));
  t.finish();
  return m;
}

// A rectangle's ranges (x_cm with y_cm or rows), or a circle's centre_cm and radius_cm.
void read_region_shape(TableReader& t, RegionSpec& r, double row_pitch) {
  if (t.has("center_cm") || t.has("radius_cm")) {
    r.shape = RegionShape::Circle;
    for (const char* key : {"x_cm", "y_cm", "rows"})
      if (t.has(key))
        t.fail(key, "(with a circle's center_cm or radius_cm)", "a rectangle's x_cm and y_cm (or rows), or a circle's center_cm and radius_cm");
    r.center_cm = t.required_pair("center_cm", closed(-kBig, kBig));
    r.radius_cm = t.required_number("radius_cm", open_closed(0, kBig));
    r.x_cm = {r.center_cm[0] - r.radius_cm, r.center_cm[0] + r.radius_cm};
    r.y_cm = {r.center_cm[1] - r.radius_cm, r.center_cm[1] + r.radius_cm};
    return;
  }
  r.x_cm = t.required_pair("x_cm", closed(-kBig, kBig));
  if (t.has("rows")) {
    const auto rows = t.required_pair("rows", closed(0, 1e7));
    if (rows[0] != std::floor(rows[0]) || rows[1] != std::floor(rows[1])) t.fail("rows", show(rows), "two whole row numbers");
    r.y_cm = {rows[0] * row_pitch, rows[1] * row_pitch};
    if (t.has("y_cm")) t.fail("y_cm", "(with rows)", "exactly one of y_cm and rows");
  } else {
    r.y_cm = t.required_pair("y_cm", closed(-kBig, kBig));
  }
  if (r.x_cm[1] < r.x_cm[0]) t.fail("x_cm", show(r.x_cm), "[min, max] with min <= max");
  if (r.y_cm[1] < r.y_cm[0]) t.fail(t.has("rows") ? "rows" : "y_cm", show(r.y_cm), "[min, max] with min <= max");
}

RegionSpec read_region(TableReader& t, const std::vector<std::string>& materials, double row_pitch) {
  RegionSpec r;
  r.hole = t.boolean("hole", r.hole);
  if (!r.hole) r.material = t.required_string("material", materials);
  read_region_shape(t, r, row_pitch);
  t.finish();
  return r;
}

Extent extent_of(const std::vector<RegionSpec>& regions) {
  Extent e;
  for (const auto& r : regions) {
    if (r.hole) continue;
    e.x0 = std::min(e.x0, r.x_cm[0]);
    e.x1 = std::max(e.x1, r.x_cm[1]);
    e.y0 = std::min(e.y0, r.y_cm[0]);
    e.y1 = std::max(e.y1, r.y_cm[1]);
  }
  return e;
}

// Places a field's circles clear of those placed before (the regions' circles, earlier fields'),
// or refuses the scene naming its count (or area fraction) and what did not fit.
void place_circles(TableReader& t, HoleFieldSpec& f, std::vector<Circle>& placed) {
  HoleFieldRequest r;
  r.x_min = f.box_cm[0];
  r.x_max = f.box_cm[1];
  r.y_min = f.box_cm[2];
  r.y_max = f.box_cm[3];
  r.count = f.count;
  r.area_fraction = f.area_fraction;
  r.radius_min = f.radius_cm[0];
  r.radius_max = f.radius_cm[1];
  r.min_ligament = f.min_ligament_cm;
  r.seed = static_cast<std::uint64_t>(f.seed);
  r.obstacles = placed;
  const HoleField field = place_hole_field(r);
  if (!field.complete()) {
    std::ostringstream why;
    why << "placed " << field.circles.size() << " of " << field.wanted << " circles in [" << r.x_min << ", " << r.x_max
        << "] x [" << r.y_min << ", " << r.y_max << "] cm; the next (radius "
        << (field.circles.empty() ? r.radius_max : field.circles.back().radius)
        << " cm or less) found no place keeping min_ligament_cm = " << r.min_ligament << " in " << kTriesPerCircle
        << " tries: fewer or smaller circles, a smaller ligament or a larger box";
    if (f.area_fraction > 0) t.fail("area_fraction", show(f.area_fraction), why.str());
    t.fail("count", std::to_string(f.count), why.str());
  }
  f.placed = field.circles;
  placed.insert(placed.end(), field.circles.begin(), field.circles.end());
}

// [[hole_field]]: its keys, then its circles, placed in its box (default: the body's extent).
HoleFieldSpec read_hole_field(TableReader& t, const std::vector<std::string>& materials, const Extent& e,
                              std::vector<Circle>& placed) {
  HoleFieldSpec f;
  f.line = t.line();
  if (t.has("material")) f.material = t.required_string("material", materials);
  if (t.has("count") == t.has("area_fraction"))
    t.fail("count", t.has("count") ? "(with area_fraction)" : "(missing)", "exactly one of count and area_fraction");
  if (t.has("count")) {
    const double n = t.required_number("count", closed(1, 1e6));
    if (n != std::floor(n)) t.fail("count", show(n), "a whole number in [1, 1e6]");
    f.count = static_cast<std::size_t>(n);
  } else {
    f.area_fraction = t.required_number("area_fraction", {0.0, 0.6, true, false});
  }
  if (t.has("radius_cm") == t.has("radius_range_cm"))
    t.fail("radius_cm", t.has("radius_cm") ? "(with radius_range_cm)" : "(missing)",
           "exactly one of radius_cm and radius_range_cm = [min, max]");
  if (t.has("radius_cm")) {
    const double r = t.required_number("radius_cm", open_closed(0, kBig));
    f.radius_cm = {r, r};
  } else {
    f.radius_cm = t.required_pair("radius_range_cm", open_closed(0, kBig));
    if (f.radius_cm[1] < f.radius_cm[0]) t.fail("radius_range_cm", show(f.radius_cm), "[min, max] with min <= max");
  }
  f.min_ligament_cm = t.number("min_ligament_cm", f.min_ligament_cm, closed(0, kBig));
  f.seed = t.number("seed", f.seed, closed(0, 9007199254740992.0));
  if (f.seed != std::floor(f.seed)) t.fail("seed", show(f.seed), "a whole number in [0, 2^53]");
  f.x_cm = t.optional_pair("x_cm", closed(-kBig, kBig));
  f.y_cm = t.optional_pair("y_cm", closed(-kBig, kBig));
  for (const char* key : {"x_cm", "y_cm"}) {
    const auto& v = std::string(key) == "x_cm" ? f.x_cm : f.y_cm;
    if (v && !((*v)[1] > (*v)[0])) t.fail(key, show(*v), "[min, max] with min < max");
  }
  f.box_cm = {f.x_cm ? (*f.x_cm)[0] : e.x0, f.x_cm ? (*f.x_cm)[1] : e.x1, f.y_cm ? (*f.y_cm)[0] : e.y0,
              f.y_cm ? (*f.y_cm)[1] : e.y1};
  t.finish();
  place_circles(t, f, placed);
  return f;
}

NotchSpec read_notch(TableReader& t, const Extent& e, double spacing, double row_pitch) {
  NotchSpec n;
  if (t.has("above_row")) {
    const double row = t.required_number("above_row", closed(0, 1e7));
    if (row != std::floor(row)) t.fail("above_row", show(row), "a whole row number");
    const auto x = t.required_pair("x_cm", closed(-kBig, kBig));
    const double y = (row + 0.5) * row_pitch + e.y0;
    n.from_cm = {x[0], y};
    n.to_cm = {x[1], y};
  } else {
    n.from_cm = t.required_pair("from_cm", closed(-kBig, kBig));
    n.to_cm = t.required_pair("to_cm", closed(-kBig, kBig));
  }
  const double tol = 1e-9 + 1e-6 * spacing;
  auto inside = [&](const std::array<double, 2>& p) {
    return p[0] >= e.x0 - tol && p[0] <= e.x1 + spacing + tol && p[1] >= e.y0 - tol && p[1] <= e.y1 + tol;
  };
  const char* key = t.has("above_row") ? "x_cm" : "to_cm";
  if (!inside(n.from_cm) || !inside(n.to_cm))
    t.fail(key, show(n.from_cm) + " to " + show(n.to_cm),
           "inside the body [" + show(e.x0) + ", " + show(e.x1) + "] x [" + show(e.y0) + ", " + show(e.y1) +
               "] cm (a notch no longer than the body)");
  if (n.from_cm == n.to_cm) t.fail(key, show(n.to_cm), "a notch of non-zero length");
  t.finish();
  return n;
}

// A patch along an edge: x_cm on a top or bottom edge, y_cm on a left or right one, [min, max].
template <class Patch>
void read_range_along_edge(TableReader& t, Patch& p) {
  const bool horizontal = p.edge == Edge::Top || p.edge == Edge::Bottom;
  const char* key = horizontal ? "x_cm" : "y_cm";
  const char* other = horizontal ? "y_cm" : "x_cm";
  if (t.has(other))
    t.fail(other, show(t.required_pair(other, closed(-kBig, kBig))),
           std::string("only with edge ") + (horizontal ? "\"left\" or \"right\"" : "\"top\" or \"bottom\""));
  auto& range = horizontal ? p.x_cm : p.y_cm;
  range = t.optional_pair(key, closed(-kBig, kBig));
  if (range && (*range)[1] < (*range)[0]) t.fail(key, show(*range), "[min, max] with min <= max");
}

GripSpec read_grip(TableReader& t) {
  GripSpec g;
  g.line = t.line();
  g.edge = t.required_choice("edge", kEdgeNames);
  read_range_along_edge(t, g);
  g.velocity_cm_s = t.required_pair("velocity_cm_s", closed(-1e7, 1e7));
  g.hold_tangential = t.boolean("hold_tangential", g.hold_tangential);
  const bool horizontal = g.edge == Edge::Top || g.edge == Edge::Bottom;
  if (!g.hold_tangential && g.velocity_cm_s[horizontal ? 0 : 1] != 0.0)
    t.fail("velocity_cm_s", show(g.velocity_cm_s),
           std::string("0 along the edge (") + (horizontal ? "x" : "y") + ") with hold_tangential = false");
  t.finish();
  return g;
}

TractionSpec read_traction(TableReader& t, double end_ms) {
  TractionSpec s;
  s.line = t.line();
  s.edge = t.required_choice("edge", kEdgeNames);
  read_range_along_edge(t, s);
  s.traction_MPa = t.required_pair("traction_MPa", closed(-1e6, 1e6));
  if (s.traction_MPa[0] == 0.0 && s.traction_MPa[1] == 0.0)
    t.fail("traction_MPa", show(s.traction_MPa), "a non-zero traction");
  s.from_ms = t.number("from_ms", s.from_ms, closed(0, end_ms));
  s.until_ms = t.optional_number("until_ms", closed(0, kBig));
  if (s.until_ms && !(*s.until_ms > s.from_ms))
    t.fail("until_ms", show(*s.until_ms), "after from_ms = " + show(s.from_ms));
  t.finish();
  return s;
}

// The particles a support or the load acts on: an edge, optionally only those with x in x_cm
// (top and bottom edges).
template <class Patch>
void read_patch(TableReader& t, Patch& p) {
  p.line = t.line();
  p.edge = t.required_choice("edge", kEdgeNames);
  p.x_cm = t.optional_pair("x_cm", closed(-kBig, kBig));
  if (p.x_cm && (*p.x_cm)[1] < (*p.x_cm)[0]) t.fail("x_cm", show(*p.x_cm), "[min, max] with min <= max");
  if (p.x_cm && p.edge != Edge::Top && p.edge != Edge::Bottom)
    t.fail("x_cm", show(*p.x_cm), "only with edge \"top\" or \"bottom\"");
}

SupportSpec read_support(TableReader& t) {
  SupportSpec s;
  read_patch(t, s);
  s.kind = t.choice("kind", s.kind, kSupportKindNames);
  if (s.kind != SupportKind::Hold && s.edge != Edge::Top && s.edge != Edge::Bottom)
    t.fail("edge", edge_name(s.edge), "\"top\" or \"bottom\" for a rigid support (kind \"roller\" or \"platen\")");
  if (s.kind == SupportKind::Roller) {
    if (s.x_cm) t.fail("x_cm", show(*s.x_cm), "no x_cm for a roller (center_x_cm and radius_cm place it)");
    s.center_x_cm = t.required_number("center_x_cm", closed(-kBig, kBig));
    s.radius_cm = t.required_number("radius_cm", open_closed(0, kBig));
  } else if (s.kind == SupportKind::Platen) {
    if (!s.x_cm) t.fail("x_cm", "(missing)", "the platen's flat [min, max], cm");
    s.radius_cm = t.number("radius_cm", s.radius_cm, closed(0, kBig));
  }
  if (s.kind != SupportKind::Hold)
    s.stiffness_dyn_per_cm = t.number("stiffness_dyn_per_cm", s.stiffness_dyn_per_cm, closed(0, 1e30));
  t.finish();
  return s;
}

LoadSpec read_load(TableReader t) {
  LoadSpec l;
  read_patch(t, l);
  l.velocity_cm_s = t.required_pair("velocity_cm_s", closed(-1e7, 1e7));
  if (l.velocity_cm_s[0] == 0.0 && l.velocity_cm_s[1] == 0.0)
    t.fail("velocity_cm_s", show(l.velocity_cm_s), "a non-zero velocity (displacement control)");
  l.hold_x = t.boolean("hold_x", l.hold_x);
  l.ramp_ms = t.number("ramp_ms", l.ramp_ms, closed(0, kBig));
  t.finish();
  return l;
}

IndenterSpec read_indenter(TableReader t) {
  IndenterSpec d;
  d.line = t.line();
  d.shape = t.choice("shape", d.shape, kStrikerShapeNames);
  const bool cylinder = d.shape == StrikerShape::Cylinder;
  d.radius_cm = cylinder ? t.required_number("radius_cm", open_closed(0, kBig)) : t.number("radius_cm", 0, closed(0, kBig));
  if (d.shape == StrikerShape::Flat) {
    d.width_cm = t.required_number("width_cm", open_closed(0, kBig));
    if (2.0 * d.radius_cm > d.width_cm)
      t.fail("radius_cm", show(d.radius_cm), "at most half of width_cm (" + show(0.5 * d.width_cm) + ")");
  }
  if (d.shape == StrikerShape::Wedge) d.half_angle_deg = t.required_number("half_angle_deg", closed(1.0, 89.0));
  if (!cylinder) {
    d.height_cm = t.required_number("height_cm", open_closed(0, kBig));
    if (d.height_cm < 4.0 * d.radius_cm)
      t.fail("height_cm", show(d.height_cm), "at least four times radius_cm (" + show(4.0 * d.radius_cm) + ")");
  }
  d.mass_per_thickness_g_per_cm = t.required_number("mass_per_thickness_g_per_cm", open_closed(0, 1e12));
  d.tip_cm = t.required_pair("tip_cm", closed(-kBig, kBig));
  d.velocity_cm_s = t.pair("velocity_cm_s", d.velocity_cm_s, closed(-1e7, 1e7));
  d.gravity_cm_s2 = t.number("gravity_cm_s2", d.gravity_cm_s2, closed(0, 1e9));
  d.stiffness_dyn_per_cm = t.number("stiffness_dyn_per_cm", d.stiffness_dyn_per_cm, closed(0, 1e30));
  d.guided = t.boolean("guided", d.guided);
  if (d.guided && d.velocity_cm_s[0] != 0.0)
    t.fail("velocity_cm_s", show(d.velocity_cm_s), "[0, vy] for a guided striker (guided = false lets it move in x)");
  t.finish();
  return d;
}

ContactSpec read_contact(TableReader t) {
  ContactSpec c;
  c.enabled = t.boolean("enabled", c.enabled);
  c.stiffness_dyn_per_cm = t.number("stiffness_dyn_per_cm", c.stiffness_dyn_per_cm, closed(0, 1e30));
  c.skin = t.number("skin", c.skin, {0.0, 1.0, true, false});
  t.finish();
  return c;
}

InterfaceSpec read_interface(TableReader t) {
  InterfaceSpec i;
  i.stiffness_dyn_per_cm = t.number("stiffness_dyn_per_cm", i.stiffness_dyn_per_cm, closed(0, 1e30));
  i.failure_strain = t.number("failure_strain", i.failure_strain, closed(0, 10));
  t.finish();
  return i;
}

TimeSpec read_time(TableReader t) {
  TimeSpec s;
  s.step_fraction = t.number("step_fraction", s.step_fraction, open_closed(0, 1));
  s.max_compression = t.number("max_compression", s.max_compression, {0.0, 0.5, false, true});
  s.adaptive = t.boolean("adaptive", s.adaptive);
  s.max_energy_error = t.number("max_energy_error", s.max_energy_error, open_closed(0, kBig));
  s.precision = t.choice("precision", s.precision, kPrecisionNames);
  s.end_ms = t.required_number("end_ms", open_closed(0, kBig));
  t.finish();
  return s;
}

DampingSpec read_damping(TableReader t) {
  DampingSpec d;
  d.coefficient_per_s = t.number("coefficient_per_s", d.coefficient_per_s, closed(0, 1e12));
  t.finish();
  return d;
}

InitialSpec read_initial(TableReader t) {
  InitialSpec i;
  i.velocity_profile = t.boolean("velocity_profile", i.velocity_profile);
  t.finish();
  return i;
}

StopSpec read_stop(TableReader t) {
  StopSpec s;
  s.tip_reaches_x_cm = t.optional_number("tip_reaches_x_cm", closed(-kBig, kBig));
  s.tip_reaches_y_cm = t.optional_number("tip_reaches_y_cm", closed(-kBig, kBig));
  s.delay_ms = t.number("delay_ms", s.delay_ms, closed(0, kBig));
  t.finish();
  return s;
}

CrackSpec read_crack(TableReader t) {
  CrackSpec c;
  c.direction = t.optional_pair("direction", closed(-1, 1));
  if (c.direction && std::hypot((*c.direction)[0], (*c.direction)[1]) < 1e-6)
    t.fail("direction", show(*c.direction), "a non-zero direction");
  c.mouth_cm = t.optional_pair("mouth_cm", closed(-kBig, kBig));
  c.join = t.choice("join", c.join, kCrackJoinNames);
  c.speed_window_ms = t.number("speed_window_ms", c.speed_window_ms, open_closed(0, kBig));
  t.finish();
  return c;
}

OutputSpec read_output(TableReader t, double end_ms) {
  OutputSpec o;
  o.sample_interval_ms = t.number("sample_interval_ms", o.sample_interval_ms, open_closed(0, kBig));
  if (o.sample_interval_ms > end_ms)
    t.fail("sample_interval_ms", show(o.sample_interval_ms), "at most time.end_ms = " + show(end_ms));
  // Frames are drawn at samples, so they cannot come more often than samples do.
  o.frames_every_ms = t.optional_number("frames_every_ms", closed(o.sample_interval_ms, end_ms));
  // Snapshots too are taken at samples; 0 turns them off.
  o.load_filter_ms = t.number("load_filter_ms", std::min(o.load_filter_ms, end_ms), closed(0, end_ms));
  o.snapshots_every_ms = t.number("snapshots_every_ms", std::min(o.snapshots_every_ms, end_ms), closed(0, end_ms));
  if (o.snapshots_every_ms > 0 && o.snapshots_every_ms < o.sample_interval_ms)
    t.fail("snapshots_every_ms", show(o.snapshots_every_ms),
           "0 (none) or at least output.sample_interval_ms = " + show(o.sample_interval_ms));
  o.checkpoint_every_ms = t.number("checkpoint_every_ms", o.checkpoint_every_ms, closed(0, kBig));
  o.breaks = t.boolean("breaks", o.breaks);
  if (const auto size = t.optional_pair("frame_size", closed(150, 8192))) {
    if ((*size)[0] != std::floor((*size)[0]) || (*size)[1] != std::floor((*size)[1]) || (*size)[0] < 200)
      t.fail("frame_size", show(*size), "[width, height] in whole pixels, width in [200, 8192], height in [150, 8192]");
    o.frame_size_px = std::array<int, 2>{static_cast<int>((*size)[0]), static_cast<int>((*size)[1])};
  }
  t.finish();
  return o;
}

RenderSpec read_render(TableReader t) {
  RenderSpec r;
  r.layout = t.choice("layout", r.layout, kFrameLayoutNames);
  r.view = t.choice("view", r.view, kFrameViewNames);
  r.window_x_cm = t.optional_pair("window_x_cm", closed(-kBig, kBig));
  r.window_y_cm = t.optional_pair("window_y_cm", closed(-kBig, kBig));
  if (r.view == FrameView::Window) {
    for (const char* key : {"window_x_cm", "window_y_cm"}) {
      const auto& w = std::string(key) == "window_x_cm" ? r.window_x_cm : r.window_y_cm;
      if (!w) t.fail(key, "(missing)", "[min, max] in cm, needed by view = \"window\"");
      if (!((*w)[1] > (*w)[0])) t.fail(key, show(*w), "[min, max] with min < max");
    }
  } else if (r.window_x_cm || r.window_y_cm) {
    t.fail(r.window_x_cm ? "window_x_cm" : "window_y_cm",
           std::string("(with view = \"") + option_name(kFrameViewNames, r.view) + "\")", "only with view = \"window\"");
  }
  if (r.layout == FrameLayout::BandAndCloseup && r.view == FrameView::Fit)
    t.fail("view", "\"fit\"", "\"auto\", \"window\" or \"follow_tip\" (the close-up of band_and_closeup)");
  r.closeup_width_cm = t.number("closeup_width_cm", r.closeup_width_cm, closed(0, kBig));
  r.margin_cm = t.optional_number("margin_cm", closed(0, kBig));
  r.bonds = t.boolean("bonds", r.bonds);
  r.material_outlines = t.choice("material_outlines", r.material_outlines, kMaterialOutlinesNames);
  r.closeup_frames = t.boolean("closeup_frames", r.closeup_frames);
  t.finish();
  return r;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw SceneError(path, static_cast<long>(e.source().begin.line), "(syntax)", "(not TOML)",
                     std::string(e.description()));
  }
  Scene s;
  s.source_path = path;
  s.source_text = text;
  TableReader top(root, "", path);
  s.name = top.required_string("name");
  if (s.name.empty() || s.name.find_first_of("/\\ \t\n") != std::string::npos || s.name[0] == '.')
    top.fail("name", "\"" + s.name + "\"", "a non-empty name without spaces or slashes (it names the run directory)");
  s.description = top.string("description", "");

  s.lattice = read_lattice(top.table("lattice"));

  for (TableReader& t : top.tables("material")) s.materials.push_back(read_material(t, s.lattice.spacing_cm));
  if (s.materials.empty()) top.fail("material", "(missing)", "at least one [[material]]");
  for (std::size_t i = 0; i < s.materials.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.materials[i].name == s.materials[j].name)
        top.fail("material", "\"" + s.materials[i].name + "\"", "material names must be unique");
  std::vector<std::string> names;
  for (const auto& m : s.materials) names.push_back(m.name);

  const double row_pitch = s.lattice.spacing_cm * std::sqrt(3.0) / 2.0;
  for (TableReader& t : top.tables("region")) s.regions.push_back(read_region(t, names, row_pitch));
  if (std::none_of(s.regions.begin(), s.regions.end(), [](const RegionSpec& r) { return !r.hole; }))
    top.fail("region", "(missing)", "at least one [[region]] that is not a hole");

  const Extent extent = extent_of(s.regions);
  // A field keeps clear of the circles of the regions and of the fields before it.
  std::vector<Circle> placed;
  for (const RegionSpec& r : s.regions)
    if (r.shape == RegionShape::Circle) placed.push_back({r.center_cm[0], r.center_cm[1], r.radius_cm});
  for (TableReader& t : top.tables("hole_field")) s.hole_fields.push_back(read_hole_field(t, names, extent, placed));
  for (TableReader& t : top.tables("notch")) s.notches.push_back(read_notch(t, extent, s.lattice.spacing_cm, row_pitch));
  for (TableReader& t : top.tables("grip")) s.grips.push_back(read_grip(t));
  for (TableReader& t : top.tables("support")) s.supports.push_back(read_support(t));
  if (top.has("load")) s.load = read_load(top.table("load"));
  if (top.has("indenter")) s.indenter = read_indenter(top.table("indenter"));
  s.contact = read_contact(top.table("contact"));
  s.interface = read_interface(top.table("interface"));
  s.time = read_time(top.table("time"));
  for (TableReader& t : top.tables("traction")) s.tractions.push_back(read_traction(t, s.time.end_ms));
  s.damping = read_damping(top.table("damping"));
  s.initial = read_initial(top.table("initial"));
  s.stop = read_stop(top.table("stop"));
  s.crack = read_crack(top.table("crack"));
  s.output = read_output(top.table("output"), s.time.end_ms);
  s.render = read_render(top.table("render"));
  top.finish();
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, "(file)", "(unreadable)", "a readable scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace hlpm
