#include "study/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/materials.hpp"
#include "core/overloaded.hpp"
#include "core/units.hpp"
#include "io/csv_writer.hpp"
#include "io/gnuplot.hpp"
#include "io/run_directory.hpp"
#include "io/run_recorder.hpp"
#include "run/run_service.hpp"
#include "scene/assemble.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep.hpp"

namespace hlpm::study {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string fraction_text(double f) { return format_number(f); }

// The notch lies on a row of the lattice (within round-off)?
bool on_row(double y, double y0, double pitch) {
  const double k = (y - y0) / pitch;
  return std::abs(k - std::round(k)) < 1e-6;
}

}  // namespace

namespace {

void refine_spacing(Scene& r, const Scene& scene, int n, std::vector<std::string>*) {
  r.lattice.spacing_cm = scene.lattice.spacing_cm / static_cast<double>(n);
}

void refine_materials(Scene& r, const Scene& scene, int, std::vector<std::string>*) {
  for (MaterialSpec& m : r.materials)
    std::visit(Overloaded{[&](LennardJonesSpec& lj) {
                            if (!lj.G) return;
                            const double E = lennard_jones_from_G(lj.p, lj.q, scene.lattice.spacing_cm, *lj.G).youngs_modulus();
                            lj.youngs_modulus_GPa = E / units::dyn_per_cm2_per_GPa;
                            lj.G.reset();
                          },
                          [](LinearBrittleSpec&) {}, [](CohesiveSpec&) {}},
               m.law);
}

void refine_interface(Scene& r, const Scene& scene, int n, std::vector<std::string>*) {
  r.interface.stiffness_dyn_per_cm = scene.interface.stiffness_dyn_per_cm / static_cast<double>(n);
}

void refine_contact(Scene& r, const Scene& scene, int n, std::vector<std::string>*) {
  r.contact.stiffness_dyn_per_cm = scene.contact.stiffness_dyn_per_cm / static_cast<double>(n);
}

void refine_supports(Scene& r, const Scene& scene, int n, std::vector<std::string>*) {
  for (std::size_t i = 0; i < r.supports.size(); ++i)
    r.supports[i].stiffness_dyn_per_cm = scene.supports[i].stiffness_dyn_per_cm / static_cast<double>(n);
}

void refine_indenter(Scene& r, const Scene& scene, int n, std::vector<std::string>*) {
  if (r.indenter) r.indenter->stiffness_dyn_per_cm = scene.indenter->stiffness_dyn_per_cm / static_cast<double>(n);
}

// A horizontal notch on a row of the finer lattice moves half a row pitch towards the body's
// centre (a notch must lie between two rows). The crack mouth default (the first notch) moves
// with it; an explicit mouth stays where the scene put it.
void refine_notches(Scene& r, const Scene& scene, int n, std::vector<std::string>* notes) {
  if (n == 1) return;
  double y0 = 1e300, y1 = -1e300;
  for (const RegionSpec& g : scene.regions) {
    if (g.hole) continue;
    y0 = std::min(y0, g.y_cm[0]);
    y1 = std::max(y1, g.y_cm[1]);
  }
  const double pitch = r.lattice.spacing_cm * std::sqrt(3.0) / 2.0;
  const double centre = 0.5 * (y0 + y1);
  for (std::size_t i = 0; i < r.notches.size(); ++i) {
    NotchSpec& notch = r.notches[i];
    if (notch.from_cm[1] != notch.to_cm[1] || !on_row(notch.from_cm[1], y0, pitch)) continue;
    const double y = notch.from_cm[1];
    const double moved = (y - 0.5 * pitch - centre) * (y - 0.5 * pitch - centre) <=
                                 (y + 0.5 * pitch - centre) * (y + 0.5 * pitch - centre)
                             ? y - 0.5 * pitch
                             : y + 0.5 * pitch;
    notch.from_cm[1] = notch.to_cm[1] = moved;
    if (notes)
      notes->push_back("r0/" + std::to_string(n) + ": notch " + std::to_string(i + 1) + " at y = " + fmt(y, 6) +
                       " cm lies on a row of the finer lattice; moved half a row pitch to y = " + fmt(moved, 6) +
                       " cm (" + fmt(std::abs(moved - y), 3) + " cm)");
  }
}

}  // namespace

// The one table of refinement (docs/verification.md, "how each key scales"). A stiffness in
// dyn/cm stands for an S0 = E r0 (a bond's, a contact pair's, a tool's penalty spring on one
// particle): the same E on a lattice n times finer, whose particles are r0/n thick, has 1/n of
// it. A support's and the striker's stiffness are two of them: the default is the stiffest S0
// the tool touches, which falls with 1/n by itself, so a value the scene sets falls with it, and
// the tool keeps its stiffness relative to the bonds it presses on.
const std::vector<RefinementRule>& refinement_rules() {
  static const std::vector<RefinementRule> rules{
      {"lattice.spacing_cm", "r0 / n", "the refinement itself", refine_spacing},
      {"material.G (LJ)", "replaced by the E it gives at the scene's r0",
       "G depends on r0 (S0-like); E and (p, q) are the material, and the loader recalibrates G, H for r0/n",
       refine_materials},
      {"interface.stiffness_dyn_per_cm", "1 / n", "an interface bond's S0 = E r0", refine_interface},
      {"contact.stiffness_dyn_per_cm", "1 / n", "a contact pair's S0 = E r0", refine_contact},
      {"support.stiffness_dyn_per_cm", "1 / n",
       "a tool's penalty spring on one particle, by default the touched S0 = E r0", refine_supports},
      {"indenter.stiffness_dyn_per_cm", "1 / n",
       "the striker's penalty spring on one particle, by default the stiffest S0 = E r0 (its mass, "
       "mass_per_thickness_g_per_cm times the thickness r0, falls with 1/n as the particles' do)",
       refine_indenter},
      {"notch.from_cm[1], notch.to_cm[1] (horizontal)", "moved r0/n sqrt(3)/4 towards the centre if on a row",
       "a notch must lie between two rows of the finer lattice", refine_notches},
  };
  return rules;
}

Scene refine_scene(const Scene& scene, int n, std::vector<std::string>* notes) {
  if (n < 1) throw std::invalid_argument("refinement must be a whole number >= 1");
  Scene r = scene;
  for (const RefinementRule& rule : refinement_rules()) rule.apply(r, scene, n, notes);
  return r;
}

namespace {

std::vector<double> checked_fractions(const StudyOptions& options) {
  if (options.dt_fractions.size() < 2) throw std::invalid_argument("--dt-fractions: at least two fractions");
  std::vector<double> fractions = options.dt_fractions;
  std::sort(fractions.begin(), fractions.end(), std::greater<>());
  if (std::adjacent_find(fractions.begin(), fractions.end()) != fractions.end())
    throw std::invalid_argument("--dt-fractions: each fraction once");
  for (double f : fractions)
    if (!(f > 0 && f <= 1)) throw std::invalid_argument("--dt-fractions: " + fmt(f) + ": fractions in (0, 1]");
  return fractions;
}

std::vector<double> checked_refinements(const StudyOptions& options) {
  if (options.refinements.size() < 2) throw std::invalid_argument("--refine: at least two refinements");
  std::vector<int> refinements = options.refinements;
  std::sort(refinements.begin(), refinements.end());
  if (std::adjacent_find(refinements.begin(), refinements.end()) != refinements.end())
    throw std::invalid_argument("--refine: each refinement once");
  for (int n : refinements)
    if (n < 1 || n > 64) throw std::invalid_argument("--refine: " + std::to_string(n) + ": whole numbers in [1, 64]");
  return {refinements.begin(), refinements.end()};
}

// The scene every run starts from: the study's window, no [stop] (it would end each run at its
// own time), no frames.
Scene study_base(const Scene& scene, const StudyOptions& options) {
  Scene base = scene;
  if (options.end_ms) base.time.end_ms = *options.end_ms;
  if (base.output.sample_interval_ms > base.time.end_ms)
    throw std::invalid_argument("--end-ms: " + fmt(base.time.end_ms) +
                                ": at least the scene's output.sample_interval_ms = " +
                                fmt(base.output.sample_interval_ms));
  base.stop.tip_reaches_x_cm.reset();
  base.stop.tip_reaches_y_cm.reset();
  base.output.frames_every_ms.reset();
  base.output.frame_size_px.reset();
  base.render = RenderSpec{};
  if (options.crack_join) base.crack.join = *options.crack_join;
  return base;
}

// The keys of the study's points: a sweep point of the study sets one of them.
constexpr const char* kStepFractionKey = "time.step_fraction";
constexpr const char* kRefinementKey = "lattice.refinement";

// The case at one point of an axis: the base scene at the point's step fraction (default the
// scene's) on the lattice refined by the point's refinement (default 1), in a precision (single
// sets the scene's; double keeps it).
Case grid_case(const Scene& base, const std::string& axis, const sweep::Point& point, Precision precision,
               std::vector<std::string>* notes) {
  Case c;
  c.axis = axis;
  c.precision = precision;
  c.step_fraction = base.time.step_fraction;
  for (const sweep::Setting& s : point.settings) {
    if (s.key == kStepFractionKey) c.step_fraction = s.value;
    else c.refinement = static_cast<int>(s.value);
  }
  c.scene = refine_scene(base, c.refinement, notes);
  c.spacing_cm = c.scene.lattice.spacing_cm;
  c.scene.time.step_fraction = c.step_fraction;
  if (precision == Precision::Single) c.scene.time.precision = Precision::Single;
  c.id = "dt" + fraction_text(c.step_fraction) + "_r0x" + std::to_string(c.refinement) +
         (precision == Precision::Single ? "_single" : "");
  return c;
}

}  // namespace

std::vector<Case> plan(const Scene& scene, const StudyOptions& options, std::vector<std::string>* notes) {
  const std::vector<double> fractions = checked_fractions(options);
  const std::vector<double> refinements = checked_refinements(options);
  const Scene base = study_base(scene, options);
  std::vector<Case> cases;
  // Each axis is a one-key sweep over its values, the other key at the scene's; the last
  // (finest) of the dt and r0 axes is the axis's reference.
  const auto add_axis = [&](const std::string& axis, const char* key, const std::vector<double>& values, Precision p) {
    for (const sweep::Point& point : sweep::plan_points({sweep::Axis{{key}, {values}}}, false, 0)) {
      Case c = grid_case(base, axis, point, p, notes);
      // The dt axis may already hold this run (a fraction equal to the scene's at n = 1).
      if (std::any_of(cases.begin(), cases.end(), [&](const Case& d) { return d.id == c.id; })) c.id += "_r0axis";
      cases.push_back(std::move(c));
    }
    if (p == Precision::Double) cases.back().reference = true;
  };
  add_axis("dt", kStepFractionKey, fractions, Precision::Double);
  add_axis("r0", kRefinementKey, refinements, Precision::Double);
  if (!options.single_precision) return cases;
  // Single precision at each step of the dt axis and at the scene's own, so that its error can
  // be set beside the time step's at the step the scene runs with.
  std::vector<double> single = fractions;
  if (std::find(single.begin(), single.end(), base.time.step_fraction) == single.end()) single.push_back(base.time.step_fraction);
  std::sort(single.begin(), single.end(), std::greater<>());
  add_axis("precision", kStepFractionKey, single, Precision::Single);
  return cases;
}

namespace {

class TipCollector final : public RunObserver {
 public:
  void on_sample(const Sample& s, const Simulation&) override {
    tips.push_back({s.time / units::s_per_ms, s.crack.main_crack, s.crack.tip_x, s.crack.tip_y});
    if (!broken_) pre_fracture_balance = std::max(pre_fracture_balance, std::abs(s.energy.balance_error()));
  }
  void on_breaks(const std::vector<BreakEvent>&, const Simulation&) override { broken_ = true; }
  std::vector<TipPoint> tips;
  double pre_fracture_balance = 0;

 private:
  bool broken_ = false;
};

}  // namespace

CaseResult run_case(const Case& c, const fs::path& run_dir, RunObserver* extra, const std::atomic<bool>* stop) {
  Assembly a = assemble(c.scene);
  CaseResult r;
  r.has_load = a.load.has_value();

  TipCollector tips;
  RunRequest request;
  request.dir = run_dir;
  request.observers.push_back(&tips);
  if (extra) request.observers.push_back(extra);
  request.stop_requested = stop;
  // A study's runs are compared by their spacing, and run on however many threads the study has.
  request.amend_summary = [&](nlohmann::ordered_json& json) {
    json.erase("threads");
    json["spacing_cm"] = c.spacing_cm;
  };
  const RunOutcome run = run_scene(c.scene, a, request);
  if (run.output_failed) throw std::runtime_error(run.facts.failure);
  if (!run.summary_error.empty()) throw std::runtime_error(run.summary_error);
  const RunSummary& s = run.summary;
  r.particles = run.facts.particles;
  r.bonds = run.facts.bonds;
  r.dt_s = run.facts.dt;
  r.stable_dt_s = run.facts.stable_dt;
  r.wall_s = run.loop_seconds;
  r.status = run.facts.status;
  r.failure = s.failure;
  r.steps = s.steps;
  r.final_dt_s = s.final_dt;
  r.step_changes = s.step_changes;
  r.end_time_ms = s.end_time / units::s_per_ms;
  if (s.crack_initiation_time) r.initiation_ms = *s.crack_initiation_time / units::s_per_ms;
  if (s.mean_crack_speed) r.mean_speed_m_per_s = *s.mean_crack_speed / units::cm_per_m;
  r.broken_bonds = run.last ? run.last->crack.broken_bonds : 0;
  r.peak_force_N = run.peak_load.value_or(s.peak_grip_force) / units::dyn_per_N;
  r.balance_error = run.last ? run.last->energy.balance_error() : 0.0;
  r.max_balance_error = s.max_abs_balance_error;
  r.tips = std::move(tips.tips);
  r.pre_fracture_balance_error = tips.pre_fracture_balance;
  return r;
}

namespace {

// One quantity compared between a run and its axis's reference.
struct Metric {
  std::string key;    // file names and CSV prefixes
  std::string title;  // tables and plots
  std::string unit;
  bool relative = true;  // a relative error is given too
  bool own = false;      // the run's own error (energy balance: exactly 0): no reference needed
  std::optional<double> tip_time_ms;
};

// A value of a metric: nullopt when the event did not happen (no initiation, no crack yet).
using Value = std::optional<std::vector<double>>;

struct Error {
  enum Kind { NotApplicable, Missing, Failed, Number } kind = NotApplicable;
  double abs = 0;
  std::optional<double> rel;
};

std::optional<std::vector<double>> tip_at(const std::vector<TipPoint>& tips, double t) {
  if (tips.empty()) return std::nullopt;
  // Samples land on steps, so the last one may fall a fraction of a step short of the window's end.
  const double slack = tips.size() > 1 ? tips.back().time_ms - tips[tips.size() - 2].time_ms : 0.0;
  if (t > tips.back().time_ms + slack || t < tips.front().time_ms) return std::nullopt;
  auto it = std::lower_bound(tips.begin(), tips.end(), t, [](const TipPoint& p, double v) { return p.time_ms < v; });
  if (it == tips.end()) it = tips.end() - 1;
  const TipPoint& b = *it;
  const TipPoint& a = it == tips.begin() ? b : *(it - 1);
  if (!a.main_crack || !b.main_crack) {
    const TipPoint& near = std::abs(a.time_ms - t) <= std::abs(b.time_ms - t) ? a : b;
    if (!near.main_crack) return std::nullopt;
    return std::vector<double>{near.x_cm, near.y_cm};
  }
  if (b.time_ms <= a.time_ms || t >= b.time_ms) return std::vector<double>{b.x_cm, b.y_cm};
  const double w = (t - a.time_ms) / (b.time_ms - a.time_ms);
  return std::vector<double>{a.x_cm + w * (b.x_cm - a.x_cm), a.y_cm + w * (b.y_cm - a.y_cm)};
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// The error of a value against another: NotApplicable when neither has the event, Missing when one does.
Error error_between(const Value& v, const Value& ref, bool relative) {
  Error e;
  if (!v && !ref) return e;
  if (!v || !ref) {
    e.kind = Error::Missing;
    return e;
  }
  e.kind = Error::Number;
  e.abs = distance(*v, *ref);
  if (relative && ref->size() == 1 && (*ref)[0] != 0) e.rel = e.abs / std::abs((*ref)[0]);
  return e;
}

struct Analysis {
  std::vector<Metric> metrics;
  std::vector<std::vector<Value>> values;   // [metric][case]
  std::vector<std::vector<Error>> errors;   // [metric][case]
  std::vector<std::size_t> reference_of;    // per case: its axis's reference case

  std::size_t metric(const std::string& key) const {
    for (std::size_t m = 0; m < metrics.size(); ++m)
      if (metrics[m].key == key) return m;
    throw std::logic_error("study: no metric " + key);
  }
};

Analysis analyse(const Scene& scene, const StudyOptions& options, const std::vector<Case>& cases,
                 const std::vector<CaseResult>& results) {
  Analysis an;
  const std::size_t n = cases.size();
  an.reference_of.resize(n);
  // The precision axis is measured against the dt axis's (double-precision) reference.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (cases[j].reference && cases[j].axis == (cases[i].axis == "precision" ? "dt" : cases[i].axis))
        an.reference_of[i] = j;

  // Tip times: given, or four evenly spaced from the dt reference's initiation to the window's end.
  std::vector<double> tip_times = options.tip_times_ms;
  if (tip_times.empty()) {
    std::size_t ref = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (cases[i].reference && cases[i].axis == "dt") ref = i;
    const double end = cases.front().scene.time.end_ms;
    const double start = results[ref].initiation_ms.value_or(0.0);
    for (int k = 1; k <= 4; ++k) tip_times.push_back(std::floor((start + k * (end - start) / 4.0) * 1e3) / 1e3);
  }

  an.metrics.push_back({"initiation_time", "crack initiation time", "ms", true, false, {}});
  for (std::size_t k = 0; k < tip_times.size(); ++k)
    an.metrics.push_back({"tip_" + std::to_string(k + 1), "tip position at " + fmt(tip_times[k]) + " ms", "cm", false,
                          false, tip_times[k]});
  an.metrics.push_back({"mean_crack_speed", "mean crack speed", "m/s", true, false, {}});
  an.metrics.push_back({"broken_bonds", "final broken bonds (scaled to the scene's r0)", "bonds", true, false, {}});
  an.metrics.push_back({"peak_force", results.empty() || results[0].has_load ? "peak load per cm of thickness"
                                                                             : "peak grip force per cm of thickness",
                        "N/cm", true, false, {}});
  an.metrics.push_back({"energy_balance", "final energy balance error", "of the work", false, true, {}});
  an.metrics.push_back(
      {"energy_balance_intact", "energy balance error before the first break", "of the work", false, true, {}});

  for (const Metric& m : an.metrics) {
    std::vector<Value> vals(n);
    for (std::size_t i = 0; i < n; ++i) {
      const CaseResult& r = results[i];
      const double scale = cases[i].spacing_cm / scene.lattice.spacing_cm;
      if (m.key == "initiation_time") {
        if (r.initiation_ms) vals[i] = std::vector<double>{*r.initiation_ms};
      } else if (m.tip_time_ms) {
        vals[i] = tip_at(r.tips, *m.tip_time_ms);
      } else if (m.key == "mean_crack_speed") {
        if (r.mean_speed_m_per_s) vals[i] = std::vector<double>{*r.mean_speed_m_per_s};
      } else if (m.key == "broken_bonds") {
        vals[i] = std::vector<double>{static_cast<double>(r.broken_bonds) * scale};
      } else if (m.key == "peak_force") {
        vals[i] = std::vector<double>{r.peak_force_N / cases[i].spacing_cm};  // thickness t = r0
      } else if (m.key == "energy_balance") {
        vals[i] = std::vector<double>{r.balance_error};
      } else {
        vals[i] = std::vector<double>{r.pre_fracture_balance_error};
      }
    }
    std::vector<Error> errs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t ref = an.reference_of[i];
      Error& e = errs[i];
      if (results[i].status != "completed" || (!m.own && results[ref].status != "completed")) {
        e.kind = Error::Failed;
        continue;
      }
      if (m.own) {
        e.kind = Error::Number;
        e.abs = std::abs((*vals[i])[0]);
        continue;
      }
      if (i == ref) continue;
      e = error_between(vals[i], vals[ref], m.relative);
    }
    an.values.push_back(std::move(vals));
    an.errors.push_back(std::move(errs));
  }
  return an;
}

double axis_h(const Case& c) { return c.axis == "r0" ? c.spacing_cm : c.step_fraction; }

// Observed orders along one axis: from the errors against the reference of successive runs,
// p = log(e1/e2)/log(h1/h2), and from successive differences of three runs with one ratio,
// p = log(|u1-u2|/|u2-u3|)/log(h1/h2) (no reference needed; unbiased by the reference's own error).
struct Orders {
  std::vector<std::string> from_reference, from_differences;
};

Orders orders(const Analysis& an, std::size_t m, const std::vector<Case>& cases, const std::vector<CaseResult>& results,
              const std::string& axis) {
  Orders o;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].axis == axis && results[i].status == "completed") idx.push_back(i);
  for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
    const Error& a = an.errors[m][idx[k]];
    const Error& b = an.errors[m][idx[k + 1]];
    if (a.kind != Error::Number || b.kind != Error::Number) continue;
    const double ratio = axis_h(cases[idx[k]]) / axis_h(cases[idx[k + 1]]);
    std::string label = (axis == "dt" ? fraction_text(cases[idx[k]].step_fraction) : "r0/" + std::to_string(cases[idx[k]].refinement)) + "->" +
                        (axis == "dt" ? fraction_text(cases[idx[k + 1]].step_fraction) : "r0/" + std::to_string(cases[idx[k + 1]].refinement));
    if (a.abs > 0 && b.abs > 0) o.from_reference.push_back(label + ": " + fmt(std::log(a.abs / b.abs) / std::log(ratio), 3));
    else o.from_reference.push_back(label + ": (error 0)");
  }
  if (an.metrics[m].own) return o;
  for (std::size_t k = 0; k + 2 < idx.size(); ++k) {
    const Value& u1 = an.values[m][idx[k]];
    const Value& u2 = an.values[m][idx[k + 1]];
    const Value& u3 = an.values[m][idx[k + 2]];
    if (!u1 || !u2 || !u3) continue;
    const double r1 = axis_h(cases[idx[k]]) / axis_h(cases[idx[k + 1]]);
    const double r2 = axis_h(cases[idx[k + 1]]) / axis_h(cases[idx[k + 2]]);
    if (std::abs(r1 - r2) > 1e-9 * r1) continue;
    const double d12 = distance(*u1, *u2), d23 = distance(*u2, *u3);
    std::string label = axis == "dt" ? fraction_text(cases[idx[k]].step_fraction) + "," +
                                           fraction_text(cases[idx[k + 1]].step_fraction) + "," +
                                           fraction_text(cases[idx[k + 2]].step_fraction)
                                     : "r0/" + std::to_string(cases[idx[k]].refinement) + ",r0/" +
                                           std::to_string(cases[idx[k + 1]].refinement) + ",r0/" +
                                           std::to_string(cases[idx[k + 2]].refinement);
    if (d12 > 0 && d23 > 0) o.from_differences.push_back(label + ": " + fmt(std::log(d12 / d23) / std::log(r1), 3));
    else o.from_differences.push_back(label + ": (difference 0)");
  }
  return o;
}

std::string cell(const Error& e, bool rel) {
  switch (e.kind) {
    case Error::NotApplicable: return "";
    case Error::Missing: return "missing";
    case Error::Failed: return "failed";
    case Error::Number: break;
  }
  if (rel) return e.rel ? format_number(*e.rel) : "";
  return format_number(e.abs);
}

std::string md_error(const Error& e, const std::string& unit) {
  switch (e.kind) {
    case Error::NotApplicable: return "-";
    case Error::Missing: return "**missing**";
    case Error::Failed: return "failed";
    case Error::Number: break;
  }
  std::string s = fmt(e.abs, 3);
  if (!unit.empty()) s.append(" ").append(unit);
  if (e.rel) s.append(" (").append(fmt(100.0 * *e.rel, 3)).append("%)");
  return s;
}

std::string md_value(const Value& v, int digits = 5) {
  if (!v) return "none";
  if (v->size() == 1) return fmt((*v)[0], digits);
  return "(" + fmt((*v)[0], digits) + ", " + fmt((*v)[1], digits) + ")";
}

bool has_precision_axis(const std::vector<Case>& cases) {
  return std::any_of(cases.begin(), cases.end(), [](const Case& c) { return c.axis == "precision"; });
}

std::string case_label(const Case& c) {
  if (c.axis == "precision") return "dt " + fraction_text(c.step_fraction) + " single";
  return c.axis == "dt" ? "dt " + fraction_text(c.step_fraction) : "r0/" + std::to_string(c.refinement);
}

// The double-precision run at the same step and r0 as a precision-axis case (dt or r0 axis).
std::optional<std::size_t> double_twin(const std::vector<Case>& cases, std::size_t i) {
  for (std::size_t j = 0; j < cases.size(); ++j)
    if (cases[j].precision == Precision::Double && cases[j].refinement == 1 &&
        cases[j].step_fraction == cases[i].step_fraction)
      return j;
  return std::nullopt;
}

// The runs on the Pareto front of (wall time, error) among those with a positive error.
std::vector<std::size_t> pareto(const std::vector<std::size_t>& idx, const std::vector<Error>& errs,
                                const std::vector<CaseResult>& results) {
  std::vector<std::size_t> sorted = idx;
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) {
    return results[a].wall_s != results[b].wall_s ? results[a].wall_s < results[b].wall_s : errs[a].abs < errs[b].abs;
  });
  std::vector<std::size_t> front;
  double best = 1e300;
  for (std::size_t i : sorted)
    if (errs[i].abs < best) {
      front.push_back(i);
      best = errs[i].abs;
    }
  return front;
}

// study.csv: wall_s is the last column and nothing else depends on the clock.
report::Table study_table(const Analysis& an, const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
  report::Table t;
  t.header = {"case", "axis", "step_fraction", "refinement", "spacing_cm", "reference", "status", "particles", "bonds",
              "steps", "particle_steps", "dt_s", "step_changes", "end_time_ms", "initiation_time_ms",
              "initiation_error_ms", "initiation_error_rel"};
  for (const Metric& m : an.metrics)
    if (m.tip_time_ms) t.header.push_back("tip_error_cm_at_" + format_number(*m.tip_time_ms) + "ms");
  for (const char* h : {"mean_crack_speed_m_per_s", "mean_crack_speed_error_m_per_s", "mean_crack_speed_error_rel",
                        "broken_bonds", "broken_bonds_scaled", "broken_bonds_error", "broken_bonds_error_rel",
                        "peak_force_N", "peak_force_N_per_cm", "peak_force_error_N_per_cm", "peak_force_error_rel",
                        "energy_balance_error", "max_energy_balance_error", "energy_balance_error_before_break",
                        "precision", "wall_s"})
    t.header.emplace_back(h);
  const std::size_t m_init = an.metric("initiation_time"), m_speed = an.metric("mean_crack_speed"),
                    m_broken = an.metric("broken_bonds"), m_peak = an.metric("peak_force");
  const auto opt = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string("none"); };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const CaseResult& r = results[i];
    const auto errors = [&](std::size_t m) { return std::vector{cell(an.errors[m][i], false), cell(an.errors[m][i], true)}; };
    std::vector<std::string> row{c.id, c.axis, format_number(c.step_fraction), std::to_string(c.refinement),
                                 format_number(c.spacing_cm), c.reference ? "1" : "0", r.status,
                                 std::to_string(r.particles), std::to_string(r.bonds), std::to_string(r.steps),
                                 std::to_string(static_cast<long long>(r.particles) * r.steps), format_number(r.dt_s),
                                 std::to_string(r.step_changes), format_number(r.end_time_ms), opt(r.initiation_ms)};
    const auto append = [&](std::vector<std::string> cells) { row.insert(row.end(), cells.begin(), cells.end()); };
    append(errors(m_init));
    for (std::size_t m = 0; m < an.metrics.size(); ++m)
      if (an.metrics[m].tip_time_ms) row.push_back(cell(an.errors[m][i], false));
    row.push_back(opt(r.mean_speed_m_per_s));
    append(errors(m_speed));
    append({std::to_string(r.broken_bonds), format_number((*an.values[m_broken][i])[0])});
    append(errors(m_broken));
    append({format_number(r.peak_force_N), format_number((*an.values[m_peak][i])[0])});
    append(errors(m_peak));
    append({format_number(r.balance_error), format_number(r.max_balance_error),
            format_number(r.pre_fracture_balance_error), precision_name(c.precision), format_number(r.wall_s)});
    t.rows.push_back(std::move(row));
  }
  return t;
}

// The series of one quantity's plot: each axis's runs with their labels, and the front.
std::vector<std::string> error_series(const Scene& scene, const std::string& key, const std::vector<std::string>& axes_shown,
                                      bool front_drawn) {
  struct Style {
    const char* axis;
    const char* points;
    const char* colour;
    const char* label_offset;
  };
  static const Style styles[] = {{"dt", "pt 7", "#1f77b4", "0,1"}, {"r0", "pt 5", "#d62728", "0,-1"},
                                 {"precision", "pt 9", "#2ca02c", "0,1"}};
  const std::string dt_title = "time step fractions at r0 = " + fmt(scene.lattice.spacing_cm) + " cm";
  std::vector<std::string> parts;
  for (const Style& s : styles) {
    if (std::find(axes_shown.begin(), axes_shown.end(), s.axis) == axes_shown.end()) continue;
    const std::string dat = "plots/" + key + "_" + s.axis + ".dat";
    const std::string axis = s.axis;
    const std::string title = axis == "dt"   ? dt_title
                              : axis == "r0" ? "lattice refined at step fraction " + fmt(scene.time.step_fraction)
                                             : "single precision, " + dt_title;
    parts.push_back(report::series(dat, std::string("using 1:2 with points ") + s.points + " ps 1.6 lc rgb '" + s.colour +
                                            "' title " + gnuplot_quoted(title)));
    parts.push_back(report::series(dat, std::string("using 1:2:3 with labels offset char ") + s.label_offset +
                                            " tc rgb '" + s.colour + "' notitle"));
  }
  if (front_drawn)
    parts.push_back(report::series("plots/" + key + "_pareto.dat",
                                   "using 1:2 with linespoints lw 2 dt 2 pt 6 ps 2.6 lc rgb 'black' title 'Pareto front'"));
  return parts;
}

// Plots: each error against wall time, the axes apart, the Pareto front marked. Writes the data
// files and returns study.gp's text; fronts[m] and pngs[m] are each quantity's front and plot.
std::string study_plots(const fs::path& dir, const Scene& scene, const Analysis& an, const std::vector<Case>& cases,
                        const std::vector<CaseResult>& results, std::vector<std::vector<std::size_t>>& fronts,
                        std::vector<std::string>& pngs) {
  fs::create_directories(dir / "plots");
  std::string gp = gnuplot_preamble("study.gp") + "set grid\nset key top right box opaque\nset xlabel 'wall time of the run (s)'\n";
  fronts.assign(an.metrics.size(), {});
  for (std::size_t m = 0; m < an.metrics.size(); ++m) {
    const Metric& mt = an.metrics[m];
    const std::vector<Error>& errs = an.errors[m];
    std::vector<std::string> axes_shown;
    std::size_t zero = 0;
    for (const std::string axis : {"dt", "r0", "precision"}) {
      report::DataFile dat{"wall_s error label (" + mt.title + ", " + axis + " axis)", {{}}};
      for (std::size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].axis != axis || errs[i].kind != Error::Number) continue;
        if (!(errs[i].abs > 0)) {
          ++zero;
          continue;
        }
        if (std::find(axes_shown.begin(), axes_shown.end(), axis) == axes_shown.end()) axes_shown.push_back(axis);
        dat.blocks[0].push_back(format_number(results[i].wall_s) + ' ' + format_number(errs[i].abs) + " \"" +
                                case_label(cases[i]) + "\"");
      }
      write_file_atomically(dir / "plots" / (mt.key + "_" + axis + ".dat"), dat.text());
    }
    // The front over every run with an error, zeros included (a run with error 0 beats every
    // slower one); the log axis cannot draw a zero, so the drawn front holds the positive ones.
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (errs[i].kind == Error::Number) candidates.push_back(i);
    fronts[m] = pareto(candidates, errs, results);
    report::DataFile front{"wall_s error: the Pareto front (no run both faster and more accurate)", {{}}};
    for (std::size_t i : fronts[m])
      if (errs[i].abs > 0) front.blocks[0].push_back(format_number(results[i].wall_s) + ' ' + format_number(errs[i].abs));
    write_file_atomically(dir / "plots" / (mt.key + "_pareto.dat"), front.text());

    pngs.push_back("error_" + mt.key + ".png");
    const std::string ylabel = mt.own ? mt.title + " (|value|, exact: 0)" : "error in " + mt.title + " (" + mt.unit + ")";
    gp += "\nset output " + gnuplot_quoted(pngs.back()) + "\nset ylabel " + gnuplot_quoted(ylabel) + "\nset title " +
          gnuplot_quoted(scene.name + ": " + mt.title +
                         (zero ? " (" + std::to_string(zero) + " run(s) with error 0 not shown)" : std::string())) +
          "\n";
    if (axes_shown.empty()) {
      gp += "unset logscale\nset xrange [0:1]\nset yrange [0:1]\nunset key\n"
            "set label 1 'no run with a positive error to plot (see study.md)' at 0.5,0.5 center\n"
            "plot 2 notitle\nunset label 1\nset xrange [*:*]\nset yrange [*:*]\nset key top right box opaque\n";
      continue;
    }
    const bool front_drawn = std::any_of(fronts[m].begin(), fronts[m].end(), [&](std::size_t i) { return errs[i].abs > 0; });
    gp += "set logscale xy\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n" +
          report::plot_command(error_series(scene, mt.key, axes_shown, front_drawn)) +
          "\nunset logscale\nset offsets 0,0,0,0\n";
  }
  return gp;
}

std::string md_head(const Scene& scene, const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
  std::ostringstream md;
  md << "# Accuracy and cost: " << scene.name << "\n\n";
  md << "Scene `" << scene.source_path << "`, r0 = " << fmt(scene.lattice.spacing_cm) << " cm, step fraction "
     << fmt(scene.time.step_fraction) << ", simulated window 0 to " << fmt(cases.front().scene.time.end_ms) << " ms for every run"
     << " (the scene's [stop] is not used, so every run covers the same window).\n\n";
  md << "- **dt axis**: step fractions";
  for (const Case& c : cases)
    if (c.axis == "dt") md << ' ' << fraction_text(c.step_fraction);
  md << " of the stable limit at the scene's r0; the reference is the smallest.\n";
  md << "- **r0 axis**: spacings";
  for (const Case& c : cases)
    if (c.axis == "r0") md << " r0/" << c.refinement << " (" << fmt(c.spacing_cm) << " cm)";
  md << " at the scene's step fraction (so dt falls with r0); the reference is the finest. The geometry keeps its"
        " cm, materials keep E and (p, q) (G, H recalibrated for each r0), the thickness is r0.\n";
  if (has_precision_axis(cases)) {
    md << "- **precision axis**: single-precision bond forces (docs/model.md 2.1) at step fractions";
    for (const Case& c : cases)
      if (c.axis == "precision") md << ' ' << fraction_text(c.step_fraction);
    md << " at the scene's r0, against the dt axis's double-precision reference (section Precision below).\n\n";
  } else {
    md << "- **Precision** is not an axis here (`--precision double`): every run is double precision.\n\n";
  }
  md << "Errors are against the reference of the run's own axis: initiation time (first broken bond of the main"
        " crack), the main crack's tip position (distance between the tips, interpolated between samples) at fixed"
        " times, the mean crack speed (initiation to cut-through or the end), the final broken-bond count scaled by"
        " r0/r0_scene (a crack of a given length breaks 1/r0 bonds per cm), the peak "
     << (results.empty() || results[0].has_load ? "load" : "grip force")
     << " per cm of thickness (the thickness is r0, so forces scale with r0), and each run's own final energy"
        " balance error. Percentages are relative errors. **missing**: the event happened in one of the two runs"
        " only; -: the reference itself, or an event in neither.\n\n";
  return md.str();
}

// The runs' table. Its rows carry the energy balance error before the first break as one
// cell more than the header names.
report::Table md_runs(const Analysis& an, const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
  report::Table t;
  t.header = {"run", "particles", "steps", "particle-steps", "wall s", "initiation ms", "error"};
  for (const Metric& m : an.metrics)
    if (m.tip_time_ms) t.header.push_back("tip at " + fmt(*m.tip_time_ms) + " ms");
  for (const char* h : {"mean speed m/s", "error", "broken bonds (scaled)", "error", "peak N/cm", "error", "balance error",
                        "balance error before break"})
    t.header.emplace_back(h);
  const std::size_t m_init = an.metric("initiation_time"), m_speed = an.metric("mean_crack_speed"),
                    m_broken = an.metric("broken_bonds"), m_peak = an.metric("peak_force");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const CaseResult& r = results[i];
    std::vector<std::string> row{
        case_label(c) + (c.reference ? " (ref)" : "") + (r.status != "completed" ? " " + r.status : ""),
        std::to_string(r.particles), std::to_string(r.steps),
        fmt(static_cast<double>(r.particles) * static_cast<double>(r.steps), 3), fmt(r.wall_s, 3),
        md_value(an.values[m_init][i]), md_error(an.errors[m_init][i], "ms")};
    for (std::size_t m = 0; m < an.metrics.size(); ++m)
      if (an.metrics[m].tip_time_ms) row.push_back(md_error(an.errors[m][i], "cm"));
    row.push_back(md_value(an.values[m_speed][i], 4));
    row.push_back(md_error(an.errors[m_speed][i], ""));
    row.push_back(std::to_string(r.broken_bonds) +
                  (c.refinement != 1 ? " (" + fmt((*an.values[m_broken][i])[0], 4) + ")" : std::string()));
    row.push_back(md_error(an.errors[m_broken][i], ""));
    row.push_back(md_value(an.values[m_peak][i], 4));
    row.push_back(md_error(an.errors[m_peak][i], ""));
    row.push_back(fmt(r.balance_error, 3));
    row.push_back(fmt(r.pre_fracture_balance_error, 3));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string md_orders(const Analysis& an, const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
  std::string md =
      "\n## Observed orders\n\n"
      "From the errors against the reference of successive runs, p = log(e1/e2)/log(h1/h2) (h: the step fraction,"
      " or r0); with the finest run as the reference, the last pair is biased upwards (for a true order 2 and halving"
      " steps it reads log2(5) = 2.32, for order 1 log2(3) = 1.58). From successive differences of three runs,"
      " p = log(|u1-u2|/|u2-u3|)/log(h1/h2), which needs no reference. The energy balance errors are the runs' own"
      " errors (exactly 0 for the exact solution), so their orders come from the errors directly. Quantities set"
      " by discrete events (a bond breaks at one step or the next, a tip sits on one bond or its neighbour) change"
      " in jumps of a step or of a bond: their orders mean something only where the errors fall steadily.\n\n";
  const auto join = [](const std::vector<std::string>& v) {
    if (v.empty()) return std::string("-");
    std::string s;
    for (std::size_t k = 0; k < v.size(); ++k) s.append(k ? "; " : "").append(v[k]);
    return s;
  };
  report::Table t;
  t.header = {"quantity", "dt: from errors", "dt: from differences", "r0: from errors", "r0: from differences"};
  for (std::size_t m = 0; m < an.metrics.size(); ++m) {
    const Orders dt = orders(an, m, cases, results, "dt"), r0 = orders(an, m, cases, results, "r0");
    t.rows.push_back({an.metrics[m].title, join(dt.from_reference), join(dt.from_differences), join(r0.from_reference),
                      join(r0.from_differences)});
  }
  return md + t.markdown();
}

// One row of the precision table: quantity m of single-precision run i beside its double twin.
std::vector<std::string> precision_row(const Analysis& an, const std::vector<Case>& cases,
                                       const std::vector<CaseResult>& results, std::size_t i, std::size_t m) {
  const std::optional<std::size_t> twin = double_twin(cases, i);
  // The double twin may sit on the r0 axis: its error here is against the dt reference too.
  const std::size_t ref = an.reference_of[i];
  const Metric& mt = an.metrics[m];
  Error failed;
  failed.kind = Error::Failed;
  const auto both_completed = [&](std::size_t a, std::size_t b) {
    return results[a].status == "completed" && results[b].status == "completed";
  };
  const std::string twin_error =
      !twin ? "-" : *twin == ref ? "- (the reference)"
            : md_error(both_completed(*twin, ref) ? error_between(an.values[m][*twin], an.values[m][ref], mt.relative)
                                                  : failed,
                       mt.unit);
  const std::string diff =
      !twin ? "-"
            : md_error(both_completed(i, *twin) ? error_between(an.values[m][i], an.values[m][*twin], false) : failed,
                       mt.unit);
  return {fraction_text(cases[i].step_fraction), mt.title, twin_error, md_error(an.errors[m][i], mt.unit), diff,
          twin ? fmt(results[*twin].wall_s, 3) : std::string("-"), fmt(results[i].wall_s, 3),
          twin && results[i].wall_s > 0 ? fmt(results[*twin].wall_s / results[i].wall_s, 3) : std::string("-")};
}

std::string md_precision(const Analysis& an, const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
  if (!has_precision_axis(cases)) return "";
  report::Table t;
  t.header = {"step", "quantity", "double: error", "single: error", "single - double", "double wall s", "single wall s",
              "speed-up"};
  // The initiation, the last tip time (the longest crack), the peak force, the broken bonds.
  std::vector<std::size_t> shown{an.metric("initiation_time")};
  for (std::size_t m = an.metrics.size(); m-- > 0;)
    if (an.metrics[m].tip_time_ms) {
      shown.push_back(m);
      break;
    }
  shown.push_back(an.metric("peak_force"));
  shown.push_back(an.metric("broken_bonds"));
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].axis == "precision")
      for (const std::size_t m : shown) t.rows.push_back(precision_row(an, cases, results, i, m));
  return "\n## Precision\n\nEach single-precision run beside the double-precision run of the same step: their errors"
         " against the dt reference, the difference between the two (what single precision itself costs in"
         " accuracy), and the wall times. Single precision is worth having where its difference is below the"
         " double run's error, the time step's own.\n\n" +
         t.markdown();
}

std::string md_tail(const Analysis& an, const std::vector<Case>& cases, const std::vector<CaseResult>& results,
                    const std::vector<std::vector<std::size_t>>& fronts, const std::vector<std::string>& pngs,
                    const std::vector<std::string>& notes) {
  std::ostringstream md;
  md << "\n## Pareto fronts\n\nFor each quantity, the runs no other run beats in both wall time and error (over every"
        " axis, each against its own reference; wall times are this machine's, so the fronts are too):\n\n";
  for (std::size_t m = 0; m < an.metrics.size(); ++m) {
    md << "- " << an.metrics[m].title << ": ";
    if (fronts[m].empty()) md << "(no run with a positive error)";
    for (std::size_t k = 0; k < fronts[m].size(); ++k)
      md << (k ? ", " : "") << case_label(cases[fronts[m][k]])
         << (an.errors[m][fronts[m][k]].abs > 0 ? "" : " (error 0, not drawn on the log axis)");
    md << " ([plot](" << pngs[m] << "))\n";
  }
  if (!notes.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& note : notes) md << "- " << note << "\n";
  }
  bool failed = false;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (!results[i].failure.empty()) {
      if (!failed) md << "\n## Failed runs\n\n";
      failed = true;
      md << "- " << cases[i].id << ": " << results[i].failure << "\n";
    }
  md << "\nEach run's own outputs (crack_tip.csv, energy.csv, summary.json, load_displacement.csv for a load) are in"
        " `runs/<run>/`.\n";
  return md.str();
}

}  // namespace

std::string write_study(const fs::path& dir, const Scene& scene, const StudyOptions& options,
                        const std::vector<Case>& cases, const std::vector<CaseResult>& results,
                        const std::vector<std::string>& notes) {
  const Analysis an = analyse(scene, options, cases, results);
  write_file_atomically(dir / "study.csv", study_table(an, cases, results).csv());
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::string> pngs;
  write_file_atomically(dir / "study.gp", study_plots(dir, scene, an, cases, results, fronts, pngs));
  write_file_atomically(dir / "study.md", md_head(scene, cases, results) + md_runs(an, cases, results).markdown() +
                                              md_orders(an, cases, results) + md_precision(an, cases, results) +
                                              md_tail(an, cases, results, fronts, pngs, notes));
  const std::string err = report::draw(dir, "study.gp", pngs,
                                      "; study.csv and study.md are written, the plots are not (run `gnuplot study.gp` in " +
                                          dir.string() + ")");
  return err.empty() ? std::to_string(pngs.size()) + " plots" : err;
}

}  // namespace hlpm::study
