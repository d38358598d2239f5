#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "scene/toml_reader.hpp"

namespace hlpm {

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

MaterialSpec read_material(TableReader& t) {
  MaterialSpec m;
  m.name = t.required_string("name");
  m.law = t.string("law", "lennard_jones", {"lennard_jones", "linear_brittle"});
  m.density_g_cm3 = t.required_number("density_g_cm3", open_closed(0, 1e3));
  // nu <= 1/3 keeps the angular-spring stiffness S_phi >= 0 (SPEC 3.3).
  m.poisson_ratio = t.number("poisson_ratio", 1.0 / 3.0, {-1.0, 1.0 / 3.0 + 1e-12, true, false});
  m.calibration = t.string("calibration", "paper", {"paper", "lattice-exact"});
  if (m.law == "lennard_jones") {
    m.p = t.required_number("p", closed(1, 64));
    m.q = t.required_number("q", closed(1, 128));
    if (m.q <= m.p) t.fail("q", show(m.q), "must exceed p = " + show(m.p) + " (q > p >= 1)");
    m.youngs_modulus_GPa = t.optional_number("youngs_modulus_GPa", open_closed(0, 1e4));
    m.G = t.optional_number("G", positive());
    if (m.youngs_modulus_GPa.has_value() == m.G.has_value())
      t.fail(m.youngs_modulus_GPa ? "G" : "youngs_modulus_GPa", m.G ? "(both given)" : "(missing)",
             "exactly one of youngs_modulus_GPa and G");
  } else {
    m.youngs_modulus_GPa = t.required_number("youngs_modulus_GPa", open_closed(0, 1e4));
    m.tensile_strength_MPa = t.required_number("tensile_strength_MPa", open_closed(0, 1e6));
    m.compressive_strength_MPa = t.number("compressive_strength_MPa", 0.0, closed(0, 1e6));
    if (m.tensile_strength_MPa * 1e-3 >= *m.youngs_modulus_GPa)
      t.fail("tensile_strength_MPa", show(m.tensile_strength_MPa), "below youngs_modulus_GPa (failure strain < 1)");
    if (m.compressive_strength_MPa * 1e-3 >= *m.youngs_modulus_GPa)
      t.fail("compressive_strength_MPa", show(m.compressive_strength_MPa),
             "below youngs_modulus_GPa (failure strain < 1)");
  }
  t.finish();
  return m;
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

  TableReader lattice = top.table("lattice");
  s.spacing_cm = lattice.required_number("spacing_cm", open_closed(0, 100));
  lattice.finish();

  for (TableReader& t : top.tables("material")) s.materials.push_back(read_material(t));
  if (s.materials.empty()) top.fail("material", "(missing)", "at least one [[material]]");
  for (std::size_t i = 0; i < s.materials.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.materials[i].name == s.materials[j].name)
        top.fail("material", "\"" + s.materials[i].name + "\"", "material names must be unique");
  std::vector<std::string> names;
  for (const auto& m : s.materials) names.push_back(m.name);

  const double row_pitch = s.spacing_cm * std::sqrt(3.0) / 2.0;
  for (TableReader& t : top.tables("region")) {
    RegionSpec r;
    r.hole = t.boolean("hole", false);
    if (!r.hole) r.material = t.required_string("material", names);
    r.x_cm = t.required_pair("x_cm", closed(-kBig, kBig));
    if (t.has("rows")) {
      const auto rows = t.required_pair("rows", closed(0, 1e7));
      if (rows[0] != std::floor(rows[0]) || rows[1] != std::floor(rows[1]))
        t.fail("rows", show(rows), "two whole row numbers");
      r.y_cm = {rows[0] * row_pitch, rows[1] * row_pitch};
      if (t.has("y_cm")) t.fail("y_cm", "(with rows)", "exactly one of y_cm and rows");
    } else {
      r.y_cm = t.required_pair("y_cm", closed(-kBig, kBig));
    }
    if (r.x_cm[1] < r.x_cm[0]) t.fail("x_cm", show(r.x_cm), "[min, max] with min <= max");
    if (r.y_cm[1] < r.y_cm[0]) t.fail(t.has("rows") ? "rows" : "y_cm", show(r.y_cm), "[min, max] with min <= max");
    t.finish();
    s.regions.push_back(r);
  }
  if (std::none_of(s.regions.begin(), s.regions.end(), [](const RegionSpec& r) { return !r.hole; }))
    top.fail("region", "(missing)", "at least one [[region]] that is not a hole");

  double x0 = kBig, x1 = -kBig, y0 = kBig, y1 = -kBig;
  for (const auto& r : s.regions) {
    if (r.hole) continue;
    x0 = std::min(x0, r.x_cm[0]);
    x1 = std::max(x1, r.x_cm[1]);
    y0 = std::min(y0, r.y_cm[0]);
    y1 = std::max(y1, r.y_cm[1]);
  }
  const double tol = 1e-9 + 1e-6 * s.spacing_cm;
  auto inside = [&](const std::array<double, 2>& p) {
    return p[0] >= x0 - tol && p[0] <= x1 + s.spacing_cm + tol && p[1] >= y0 - tol && p[1] <= y1 + tol;
  };

  for (TableReader& t : top.tables("notch")) {
    NotchSpec n;
    if (t.has("above_row")) {
      const double row = t.required_number("above_row", closed(0, 1e7));
      if (row != std::floor(row)) t.fail("above_row", show(row), "a whole row number");
      const auto x = t.required_pair("x_cm", closed(-kBig, kBig));
      const double y = (row + 0.5) * row_pitch + y0;
      n.from_cm = {x[0], y};
      n.to_cm = {x[1], y};
    } else {
      n.from_cm = t.required_pair("from_cm", closed(-kBig, kBig));
      n.to_cm = t.required_pair("to_cm", closed(-kBig, kBig));
    }
    const char* key = t.has("above_row") ? "x_cm" : "to_cm";
    if (!inside(n.from_cm) || !inside(n.to_cm))
      t.fail(key, show(n.from_cm) + " to " + show(n.to_cm),
             "inside the body [" + show(x0) + ", " + show(x1) + "] x [" + show(y0) + ", " + show(y1) +
                 "] cm (a notch no longer than the body)");
    if (n.from_cm == n.to_cm) t.fail(key, show(n.to_cm), "a notch of non-zero length");
    t.finish();
    s.notches.push_back(n);
  }

  for (TableReader& t : top.tables("grip")) {
    GripSpec g;
    g.edge = t.required_string("edge", {"top", "bottom", "left", "right"});
    g.velocity_cm_s = t.required_pair("velocity_cm_s", closed(-1e7, 1e7));
    t.finish();
    s.grips.push_back(g);
  }

  // Roller supports and the point load (SPEC 4): the particles of an edge, optionally only those
  // with x in x_cm (top and bottom edges).
  auto read_patch = [&](TableReader& t, PatchMotionSpec& m) {
    m.line = t.line();
    m.edge = t.required_string("edge", {"top", "bottom", "left", "right"});
    m.x_cm = t.optional_pair("x_cm", closed(-kBig, kBig));
    if (m.x_cm && (*m.x_cm)[1] < (*m.x_cm)[0]) t.fail("x_cm", show(*m.x_cm), "[min, max] with min <= max");
    if (m.x_cm && m.edge != "top" && m.edge != "bottom")
      t.fail("x_cm", show(*m.x_cm), "only with edge \"top\" or \"bottom\"");
  };
  for (TableReader& t : top.tables("support")) {
    PatchMotionSpec m;
    m.role = "support";
    read_patch(t, m);
    t.finish();
    s.patch_motions.push_back(m);
  }
  if (top.has("load")) {
    TableReader t = top.table("load");
    PatchMotionSpec m;
    m.role = "load";
    read_patch(t, m);
    m.velocity_cm_s = t.required_pair("velocity_cm_s", closed(-1e7, 1e7));
    if (m.velocity_cm_s[0] == 0.0 && m.velocity_cm_s[1] == 0.0)
      t.fail("velocity_cm_s", show(m.velocity_cm_s), "a non-zero velocity (displacement control)");
    m.hold_x = t.boolean("hold_x", true);
    m.hold_y = true;
    t.finish();
    s.patch_motions.push_back(m);
  }

  TableReader contact = top.table("contact");
  s.contact = contact.boolean("enabled", false);
  s.contact_stiffness = contact.number("stiffness_dyn_per_cm", 0.0, closed(0, 1e30));
  s.contact_skin = contact.number("skin", s.contact_skin, {0.0, 1.0, true, false});
  contact.finish();

  TableReader iface = top.table("interface");
  s.interface_override = {iface.number("stiffness_dyn_per_cm", 0.0, closed(0, 1e30)),
                          iface.number("failure_strain", 0.0, closed(0, 10))};
  iface.finish();

  TableReader time = top.table("time");
  s.step_fraction = time.number("step_fraction", s.step_fraction, open_closed(0, 1));
  s.max_compression = time.number("max_compression", s.max_compression, {0.0, 0.5, false, true});
  s.adaptive_step = time.boolean("adaptive", s.adaptive_step);
  s.max_energy_error = time.number("max_energy_error", s.max_energy_error, open_closed(0, kBig));
  s.end_ms = time.required_number("end_ms", open_closed(0, kBig));
  time.finish();

  TableReader damping = top.table("damping");
  s.damping_per_s = damping.number("coefficient_per_s", 0.0, closed(0, 1e12));
  damping.finish();

  TableReader initial = top.table("initial");
  s.initial_velocity_profile = initial.boolean("velocity_profile", false);
  initial.finish();

  TableReader stop = top.table("stop");
  s.stop_tip_x_cm = stop.optional_number("tip_reaches_x_cm", closed(-kBig, kBig));
  s.stop_tip_y_cm = stop.optional_number("tip_reaches_y_cm", closed(-kBig, kBig));
  s.stop_delay_ms = stop.number("delay_ms", s.stop_delay_ms, closed(0, kBig));
  stop.finish();

  TableReader crack = top.table("crack");
  s.crack_direction = crack.optional_pair("direction", closed(-1, 1));
  if (s.crack_direction && std::hypot((*s.crack_direction)[0], (*s.crack_direction)[1]) < 1e-6)
    crack.fail("direction", show(*s.crack_direction), "a non-zero direction");
  s.crack_mouth_cm = crack.optional_pair("mouth_cm", closed(-kBig, kBig));
  s.crack_join = crack.string("join", s.crack_join, {"loose_chain", "shared_particle", "neighbours"});
  s.speed_window_ms = crack.number("speed_window_ms", s.speed_window_ms, open_closed(0, kBig));
  crack.finish();

  TableReader output = top.table("output");
  s.sample_interval_ms = output.number("sample_interval_ms", s.sample_interval_ms, open_closed(0, kBig));
  if (s.sample_interval_ms > s.end_ms)
    output.fail("sample_interval_ms", show(s.sample_interval_ms), "at most time.end_ms = " + show(s.end_ms));
  // Frames are drawn at samples, so they cannot come more often than samples do.
  s.frames.every_ms = output.optional_number("frames_every_ms", closed(s.sample_interval_ms, s.end_ms));
  // Snapshots too are taken at samples; 0 turns them off.
  s.snapshots_every_ms = output.number("snapshots_every_ms", std::min(s.snapshots_every_ms, s.end_ms), closed(0, s.end_ms));
  if (s.snapshots_every_ms > 0 && s.snapshots_every_ms < s.sample_interval_ms)
    output.fail("snapshots_every_ms", show(s.snapshots_every_ms),
                "0 (none) or at least output.sample_interval_ms = " + show(s.sample_interval_ms));
  s.checkpoint_every_ms = output.number("checkpoint_every_ms", s.checkpoint_every_ms, closed(0, kBig));
  if (const auto size = output.optional_pair("frame_size", closed(150, 8192))) {
    if ((*size)[0] != std::floor((*size)[0]) || (*size)[1] != std::floor((*size)[1]) || (*size)[0] < 200)
      output.fail("frame_size", show(*size), "[width, height] in whole pixels, width in [200, 8192], height in [150, 8192]");
    s.frames.size_px = std::array<int, 2>{static_cast<int>((*size)[0]), static_cast<int>((*size)[1])};
  }
  output.finish();

  TableReader render = top.table("render");
  s.frames.layout = render.string("layout", "auto", {"auto", "single", "band_and_closeup"});
  s.frames.view = render.string("view", "auto", {"auto", "fit", "window", "follow_tip"});
  s.frames.window_x_cm = render.optional_pair("window_x_cm", closed(-kBig, kBig));
  s.frames.window_y_cm = render.optional_pair("window_y_cm", closed(-kBig, kBig));
  if (s.frames.view == "window") {
    for (const char* key : {"window_x_cm", "window_y_cm"}) {
      const auto& w = std::string(key) == "window_x_cm" ? s.frames.window_x_cm : s.frames.window_y_cm;
      if (!w) render.fail(key, "(missing)", "[min, max] in cm, needed by view = \"window\"");
      if (!((*w)[1] > (*w)[0])) render.fail(key, show(*w), "[min, max] with min < max");
    }
  } else if (s.frames.window_x_cm || s.frames.window_y_cm) {
    render.fail(s.frames.window_x_cm ? "window_x_cm" : "window_y_cm", "(with view = \"" + s.frames.view + "\")",
                "only with view = \"window\"");
  }
  if (s.frames.layout == "band_and_closeup" && s.frames.view == "fit")
    render.fail("view", "\"fit\"", "\"auto\", \"window\" or \"follow_tip\" (the close-up of band_and_closeup)");
  s.frames.closeup_width_cm = render.number("closeup_width_cm", 0.0, closed(0, kBig));
  s.frames.margin_cm = render.optional_number("margin_cm", closed(0, kBig));
  s.frames.bonds = render.boolean("bonds", false);
  s.frames.material_outlines = render.string("material_outlines", "auto", {"auto", "on", "off"});
  s.frames.closeup_frames = render.boolean("closeup_frames", false);
  render.finish();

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
