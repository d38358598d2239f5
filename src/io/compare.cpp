#include "io/compare.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "io/csv_table.hpp"

namespace hlpm::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Defaults per metric. Runs are deterministic on one machine, so these only absorb what a
// different compiler or CPU may change in a chaotic fracture: counts by a few bonds, times by
// a couple of samples, forces and energies by a percent.
const std::map<std::string, Tolerance>& default_metric_tolerances() {
  static const std::map<std::string, Tolerance> t = {
      {"particles", {0, 0}},
      {"bonds", {0, 0}},
      {"steps", {0, 1e-3}},
      {"step_changes", {0, 0}},
      {"broken_bonds", {2, 0.02}},
      {"interface_broken_bonds", {2, 0.02}},
      {"compressive_broken_bonds", {2, 0.02}},
      {"microcracks_max", {2, 0.05}},
      {"crack_initiation_time_ms", {0.02, 0}},
      {"first_break_time_ms", {0.02, 0}},
      {"cut_through_time_ms", {0.02, 0}},
      {"grip_force_drop_time_ms", {0.02, 0}},
      {"end_time_ms", {1e-9, 1e-9}},
      {"mean_crack_speed_m_per_s", {1, 0.05}},
      {"max_crack_speed_m_per_s", {1, 0.05}},
      {"roughness_cm", {0.02, 0.05}},
      {"final_tip_x_cm", {0.05, 0}},
      {"final_length_projected_cm", {0.05, 0}},
      {"peak_grip_force_N", {0, 0.01}},
      {"peak_load_N", {0, 0.01}},
      {"displacement_at_peak_cm", {1e-3, 0.01}},
      {"energy_absorbed_J", {0, 0.01}},
      {"energy_absorbed_sampled_J", {0, 0.01}},
      {"energy_balance_error", {1e-3, 0.05}},
      {"max_energy_balance_error", {1e-3, 0.05}},
      {"min_bond_length_ratio", {1e-3, 0}},
  };
  return t;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void require_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw CompareInputError(p.string() + ": missing");
}

json read_json(const fs::path& p) {
  require_file(p);
  std::ifstream in(p);
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw CompareInputError(p.string() + ": not valid JSON: " + e.what());
  }
}

// Nested objects become "parent.child" so that per-material counts get their own entries.
void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else
      out[key] = *it;
  }
}

// A run's CSV by its header; a file that does not read is bad input.
CsvTable read_table(const fs::path& p) {
  require_file(p);
  try {
    return read_csv(p);
  } catch (const CsvError& e) {
    throw CompareInputError(e.what());
  }
}

double lattice_spacing(const fs::path& run) {
  const fs::path scene = run / "scene.toml";
  require_file(scene);
  try {
    const toml::table t = toml::parse_file(scene.string());
    if (auto r0 = t["lattice"]["spacing_cm"].value<double>()) return *r0;
  } catch (const toml::parse_error& e) {
    throw CompareInputError(scene.string() + ": " + std::string(e.description()));
  }
  throw CompareInputError(scene.string() + ": no lattice.spacing_cm");
}

std::vector<std::string> frame_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Outcome {
  CompareResult& result;
  void fail(const std::string& what) {
    result.within_tolerance = false;
    result.failures.push_back(what);
  }
};

void compare_summary(const fs::path& run, const fs::path& ref, const CompareTolerances& tol, Outcome& out) {
  const json a = read_json(run / "summary.json");
  const json b = read_json(ref / "summary.json");
  if (!a.is_object() || !b.is_object()) throw CompareInputError("summary.json is not a JSON object");
  if (a.value("scene", std::string()) != b.value("scene", std::string()))
    throw CompareInputError("different scenes: " + a.value("scene", std::string("?")) + " (run) and " +
                            b.value("scene", std::string("?")) + " (reference)");
  std::map<std::string, json> fa, fb;
  flatten(a, "", fa);
  flatten(b, "", fb);
  // Keys that summary.json gained later, with the value every run had before: a reference
  // written by an earlier hlpm compares as what it was (no crushed bond was counted before, and
  // a scene without a compressive strength crushes none).
  const std::pair<const char*, json> added_later[] = {{"precision", "double"}, {"compressive_broken_bonds", 0}};
  for (const auto& [key, value] : added_later)
    if (fa.count(key) != fb.count(key)) (fa.count(key) ? fb : fa)[key] = value;
  std::vector<std::string> keys;
  for (const auto& [k, v] : fa) keys.push_back(k);
  for (const auto& [k, v] : fb)
    if (!fa.count(k)) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  json metrics = json::array();
  for (const std::string& k : keys) {
    if (metric_is_ignored(k)) continue;
    json m = {{"name", k}};
    const bool in_a = fa.count(k) > 0, in_b = fb.count(k) > 0;
    m["run"] = in_a ? fa[k] : json();
    m["reference"] = in_b ? fb[k] : json();
    bool ok = true;
    std::string why;
    if (!in_a || !in_b) {
      ok = false;
      why = std::string("only in the ") + (in_a ? "run" : "reference");
    } else if (fa[k].is_number() && fb[k].is_number()) {
      const auto it = tol.metrics.find(k);
      const Tolerance t = it != tol.metrics.end() ? it->second : tol.metric_default;
      const double x = fa[k].get<double>(), y = fb[k].get<double>();
      const double diff = std::fabs(x - y), allowed = t.abs + t.rel * std::fabs(y);
      m["abs_tolerance"] = t.abs;
      m["rel_tolerance"] = t.rel;
      m["difference"] = diff;
      ok = diff <= allowed;
      if (!ok) why = "differs by " + fmt(diff) + " (allowed " + fmt(allowed) + ")";
    } else if (fa[k] != fb[k]) {
      ok = false;
      why = "differs";
    }
    m["ok"] = ok;
    if (!ok)
      out.fail("summary.json " + k + ": " + fa[k].dump() + " vs reference " + fb[k].dump() + ": " + why);
    metrics.push_back(m);
  }
  out.result.report["metrics"] = metrics;
}

// The rows' spacing in time: the median of the steps between consecutive rows, so that a last
// row cut short by the run's end does not count; 0 with fewer than two rows.
double sample_interval_ms(const CsvTable& c, std::size_t time_column) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < c.rows.size(); ++i)
    if (c.rows[i][time_column] && c.rows[i - 1][time_column])
      steps.push_back(*c.rows[i][time_column] - *c.rows[i - 1][time_column]);
  if (steps.empty()) return 0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

void compare_crack_tip(const fs::path& run, const fs::path& ref, const CompareTolerances& tol, Outcome& out) {
  const CsvTable a = read_table(run / "crack_tip.csv");
  const CsvTable b = read_table(ref / "crack_tip.csv");
  if (a.header != b.header) throw CompareInputError("crack_tip.csv: the run's and the reference's columns differ");
  const int t = a.column("time_ms"), x = a.column("tip_x_cm"), y = a.column("tip_y_cm");
  if (t < 0 || x < 0 || y < 0) throw CompareInputError("crack_tip.csv: no time_ms, tip_x_cm or tip_y_cm column");
  const auto ti = static_cast<std::size_t>(t), xi = static_cast<std::size_t>(x), yi = static_cast<std::size_t>(y);
  const double r0 = lattice_spacing(ref);
  const double allowed = tol.tip_position_r0 * r0;
  double worst = 0, worst_time = 0;
  std::size_t presence_mismatches = 0;
  const std::size_t n = std::min(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto &ra = a.rows[i], &rb = b.rows[i];
    const bool ha = ra[xi] && ra[yi], hb = rb[xi] && rb[yi];
    if (ha != hb) {
      ++presence_mismatches;
      continue;
    }
    if (!ha) continue;
    const double d = std::hypot(*ra[xi] - *rb[xi], *ra[yi] - *rb[yi]);
    if (d > worst) {
      worst = d;
      worst_time = rb[ti].value_or(0);
    }
  }
  auto initiation = [&](const CsvTable& c) -> std::optional<double> {
    for (const auto& r : c.rows)
      if (r[xi] && r[yi]) return r[ti];
    return std::nullopt;
  };
  const auto ia = initiation(a), ib = initiation(b);
  json j = {{"rows_run", a.rows.size()},
            {"rows_reference", b.rows.size()},
            {"max_tip_deviation_cm", worst},
            {"at_time_ms", worst_time},
            {"tolerance_cm", allowed},
            {"rows_with_tip_in_one_only", presence_mismatches},
            {"initiation_time_ms_run", ia ? json(*ia) : json()},
            {"initiation_time_ms_reference", ib ? json(*ib) : json()},
            {"initiation_tolerance_ms", tol.initiation_time_ms}};
  bool ok = true;
  if (a.rows.size() != b.rows.size()) {
    ok = false;
    out.fail("crack_tip.csv: " + std::to_string(a.rows.size()) + " rows vs reference " +
             std::to_string(b.rows.size()));
  }
  if (worst > allowed) {
    ok = false;
    out.fail("crack_tip.csv: tip moved by " + fmt(worst) + " cm at t = " + fmt(worst_time) + " ms (allowed " +
             fmt(allowed) + " cm = " + fmt(tol.tip_position_r0) + " r0)");
  }
  if (ia.has_value() != ib.has_value() ||
      (ia && ib && std::fabs(*ia - *ib) > tol.initiation_time_ms)) {
    ok = false;
    out.fail("crack_tip.csv: initiation at " + (ia ? fmt(*ia) + " ms" : std::string("never")) + " vs reference " +
             (ib ? fmt(*ib) + " ms" : std::string("never")) + " (allowed " + fmt(tol.initiation_time_ms) + " ms)");
  }
  if (presence_mismatches > 0 && !(ia.has_value() != ib.has_value() ||
                                   (ia && ib && std::fabs(*ia - *ib) > tol.initiation_time_ms))) {
    // Within the initiation tolerance a tip may appear a row or two apart (as many rows as the
    // tolerance spans at the reference's sample interval, and one); later gaps are not.
    const double interval = sample_interval_ms(b, ti);
    const std::size_t allowed_rows =
        interval > 0 ? static_cast<std::size_t>(tol.initiation_time_ms / interval + 1.5) : 1;
    if (presence_mismatches > allowed_rows) {
      ok = false;
      out.fail("crack_tip.csv: " + std::to_string(presence_mismatches) + " rows have a tip in one run only");
    }
  }
  j["ok"] = ok;
  out.result.report["crack_tip"] = j;
}

void compare_load(const fs::path& run, const fs::path& ref, const CompareTolerances& tol, Outcome& out) {
  const fs::path fa = run / "load_displacement.csv", fb = ref / "load_displacement.csv";
  std::error_code ec;
  const bool ha = fs::exists(fa, ec), hb = fs::exists(fb, ec);
  if (!ha && !hb) {
    out.result.report["load_displacement"] = nullptr;
    return;
  }
  if (ha != hb) throw CompareInputError("load_displacement.csv: only in the " + std::string(ha ? "run" : "reference"));
  const CsvTable a = read_table(fa), b = read_table(fb);
  if (a.header != b.header) throw CompareInputError("load_displacement.csv: the run's and the reference's columns differ");
  json cols = json::array();
  bool ok = true;
  if (a.rows.size() != b.rows.size()) {
    ok = false;
    out.fail("load_displacement.csv: " + std::to_string(a.rows.size()) + " rows vs reference " +
             std::to_string(b.rows.size()));
  }
  const std::size_t n = std::min(a.rows.size(), b.rows.size());
  for (std::size_t c = 0; c < a.header.size(); ++c) {
    double scale = 0, worst = 0, worst_time = 0;
    for (const auto& r : b.rows)
      if (r[c]) scale = std::max(scale, std::fabs(*r[c]));
    for (std::size_t i = 0; i < n; ++i) {
      const auto &va = a.rows[i][c], &vb = b.rows[i][c];
      const double d = (va && vb) ? std::fabs(*va - *vb) : (va || vb) ? std::numeric_limits<double>::infinity() : 0;
      if (d > worst) {
        worst = d;
        worst_time = b.rows[i][0].value_or(0);
      }
    }
    const double allowed = tol.load.abs + tol.load.rel * scale;
    const bool col_ok = worst <= allowed;
    cols.push_back({{"column", a.header[c]}, {"max_deviation", worst}, {"allowed", allowed}, {"ok", col_ok}});
    if (!col_ok) {
      ok = false;
      out.fail("load_displacement.csv " + a.header[c] + ": deviates by " + fmt(worst) + " at t = " +
               fmt(worst_time) + " ms (allowed " + fmt(allowed) + ")");
    }
  }
  out.result.report["load_displacement"] = {{"columns", cols}, {"ok", ok}};
}

void compare_frames(const fs::path& run, const fs::path& ref, const CompareTolerances& tol,
                    const fs::path& report_dir, const PngCodec& png, Outcome& out) {
  const auto fa = frame_files(run / "frames"), fb = frame_files(ref / "frames");
  if (fa != fb) {
    std::string missing;
    for (const auto& f : fb)
      if (!std::binary_search(fa.begin(), fa.end(), f)) missing += " " + f + " (missing in the run)";
    for (const auto& f : fa)
      if (!std::binary_search(fb.begin(), fb.end(), f)) missing += " " + f + " (missing in the reference)";
    throw CompareInputError("frames differ: the run has " + std::to_string(fa.size()) + ", the reference " +
                            std::to_string(fb.size()) + ":" + missing);
  }
  json frames = json::array();
  for (const std::string& name : fa) {
    RgbImage ia, ib;
    try {
      ia = png.read(run / "frames" / name);
      ib = png.read(ref / "frames" / name);
    } catch (const std::exception& e) {
      throw CompareInputError(e.what());
    }
    if (ia.width != ib.width || ia.height != ib.height)
      throw CompareInputError("frames/" + name + ": " + std::to_string(ia.width) + "x" + std::to_string(ia.height) +
                              " vs reference " + std::to_string(ib.width) + "x" + std::to_string(ib.height));
    const std::size_t pixels = static_cast<std::size_t>(ia.width) * static_cast<std::size_t>(ia.height);
    double sum = 0;
    std::size_t over = 0;
    std::vector<std::uint8_t> diff(pixels * 3);
    for (std::size_t p = 0; p < pixels; ++p) {
      int worst = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const int d = std::abs(int(ia.rgb[p * 3 + c]) - int(ib.rgb[p * 3 + c]));
        sum += d;
        worst = std::max(worst, d);
      }
      const bool differs = worst > tol.frame_pixel_threshold;
      over += differs ? 1 : 0;
      // The reference faded to grey, differing pixels in red: where it moved, in context.
      const auto grey = static_cast<std::uint8_t>(
          170 + (int(ib.rgb[p * 3]) + int(ib.rgb[p * 3 + 1]) + int(ib.rgb[p * 3 + 2])) / 9);
      diff[p * 3] = differs ? 255 : grey;
      diff[p * 3 + 1] = differs ? 0 : grey;
      diff[p * 3 + 2] = differs ? 0 : grey;
    }
    const double mean = pixels ? sum / double(pixels * 3) : 0;
    const double share = pixels ? double(over) / double(pixels) : 0;
    const bool ok = mean <= tol.frame_mean_abs_diff && share <= tol.frame_pixel_share;
    json f = {{"file", "frames/" + name}, {"mean_abs_diff", mean}, {"share_over_threshold", share}, {"ok", ok}};
    if (!ok) {
      const std::string diff_name = "diff_" + name;
      png.write(report_dir / diff_name, RgbImage{ia.width, ia.height, std::move(diff)});
      f["diff_image"] = diff_name;
      out.fail("frames/" + name + ": mean abs difference " + fmt(mean) + " (allowed " +
               fmt(tol.frame_mean_abs_diff) + "), " + fmt(100 * share) + "% of pixels over " +
               std::to_string(tol.frame_pixel_threshold) + " (allowed " + fmt(100 * tol.frame_pixel_share) +
               "%), see " + diff_name);
    }
    frames.push_back(f);
  }
  out.result.report["frames"] = frames;
}

std::string markdown(const CompareResult& r, const fs::path& run, const fs::path& ref) {
  std::ostringstream md;
  md << "# hlpm compare\n\n- run: `" << run.string() << "`\n- reference: `" << ref.string() << "`\n- result: **"
     << (r.within_tolerance ? "within tolerance" : "out of tolerance") << "**\n\n";
  if (!r.failures.empty()) {
    md << "## Out of tolerance\n\n";
    for (const auto& f : r.failures) md << "- " << f << "\n";
    md << "\n";
  }
  md << "## summary.json\n\n| metric | run | reference | difference | ok |\n|---|---|---|---|---|\n";
  for (const auto& m : r.report["metrics"])
    md << "| " << m["name"].get<std::string>() << " | " << m["run"].dump() << " | " << m["reference"].dump()
       << " | " << (m.contains("difference") ? fmt(m["difference"].get<double>()) : std::string("-")) << " | "
       << (m["ok"].get<bool>() ? "yes" : "**no**") << " |\n";
  const json& c = r.report["crack_tip"];
  md << "\n## crack_tip.csv\n\n- largest tip deviation: " << fmt(c["max_tip_deviation_cm"].get<double>())
     << " cm at " << fmt(c["at_time_ms"].get<double>()) << " ms (allowed " << fmt(c["tolerance_cm"].get<double>())
     << " cm)\n- initiation: " << c["initiation_time_ms_run"].dump() << " ms vs reference "
     << c["initiation_time_ms_reference"].dump() << " ms\n- rows: " << c["rows_run"].dump() << " vs "
     << c["rows_reference"].dump() << "\n";
  if (!r.report["load_displacement"].is_null()) {
    md << "\n## load_displacement.csv\n\n| column | largest deviation | allowed | ok |\n|---|---|---|---|\n";
    for (const auto& col : r.report["load_displacement"]["columns"])
      md << "| " << col["column"].get<std::string>() << " | " << fmt(col["max_deviation"].get<double>()) << " | "
         << fmt(col["allowed"].get<double>()) << " | " << (col["ok"].get<bool>() ? "yes" : "**no**") << " |\n";
  }
  md << "\n## frames\n\n";
  if (r.report["frames"].empty()) md << "none\n";
  else {
    md << "| frame | mean abs difference | share over threshold | ok |\n|---|---|---|---|\n";
    for (const auto& f : r.report["frames"])
      md << "| " << f["file"].get<std::string>() << " | " << fmt(f["mean_abs_diff"].get<double>()) << " | "
         << fmt(f["share_over_threshold"].get<double>()) << " | "
         << (f["ok"].get<bool>() ? std::string("yes") : "**no** (" + f["diff_image"].get<std::string>() + ")")
         << " |\n";
  }
  return md.str();
}

}  // namespace

bool metric_is_ignored(const std::string& key) {
  return key == "wall_time_s" || key == "particle_steps_per_s" || key == "peak_rss_mb" || key == "threads" ||
         key == "hlpm_version";
}

CompareTolerances load_tolerances(const fs::path& file) {
  CompareTolerances tol;
  tol.metrics = default_metric_tolerances();
  if (file.empty()) return tol;
  require_file(file);
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw CompareInputError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                            std::string(e.description()));
  }
  auto where = [&](const toml::node& n) { return file.string() + ":" + std::to_string(n.source().begin.line) + ": "; };
  auto number = [&](const toml::node& n, const std::string& key) {
    if (!n.is_number()) throw CompareInputError(where(n) + key + ": not a number");
    const double v = n.value<double>().value_or(0);
    if (!(v >= 0) || !std::isfinite(v)) throw CompareInputError(where(n) + key + ": must be >= 0");
    return v;
  };
  auto tolerance = [&](const toml::node& n, const std::string& key, Tolerance base) {
    const toml::table* tt = n.as_table();
    if (!tt) throw CompareInputError(where(n) + key + ": a table with abs and/or rel");
    for (const auto& [k, v] : *tt) {
      if (k == "abs") base.abs = number(v, key + ".abs");
      else if (k == "rel") base.rel = number(v, key + ".rel");
      else throw CompareInputError(where(v) + key + "." + std::string(k.str()) + ": unknown key (abs, rel)");
    }
    return base;
  };
  for (const auto& [section, node] : t) {
    const std::string s(section.str());
    const toml::table* st = node.as_table();
    if (!st) throw CompareInputError(where(node) + s + ": must be a table");
    if (s == "metrics") {
      for (const auto& [k, v] : *st) {
        const std::string key(k.str());
        if (key == "default") {
          tol.metric_default = tolerance(v, "metrics.default", tol.metric_default);
          continue;
        }
        if (metric_is_ignored(key)) throw CompareInputError(where(v) + "metrics." + key + ": never compared");
        const auto it = tol.metrics.find(key);
        tol.metrics[key] = tolerance(v, "metrics." + key, it != tol.metrics.end() ? it->second : tol.metric_default);
      }
    } else if (s == "crack_tip") {
      for (const auto& [k, v] : *st) {
        if (k == "tip_position_r0") tol.tip_position_r0 = number(v, "crack_tip.tip_position_r0");
        else if (k == "initiation_time_ms") tol.initiation_time_ms = number(v, "crack_tip.initiation_time_ms");
        else throw CompareInputError(where(v) + "crack_tip." + std::string(k.str()) +
                                     ": unknown key (tip_position_r0, initiation_time_ms)");
      }
    } else if (s == "load_displacement") {
      tol.load = tolerance(node, "load_displacement", tol.load);
    } else if (s == "frames") {
      for (const auto& [k, v] : *st) {
        if (k == "mean_abs_diff") tol.frame_mean_abs_diff = number(v, "frames.mean_abs_diff");
        else if (k == "pixel_share") tol.frame_pixel_share = number(v, "frames.pixel_share");
        else if (k == "pixel_threshold") {
          const double x = number(v, "frames.pixel_threshold");
          if (x > 255) throw CompareInputError(where(v) + "frames.pixel_threshold: [0, 255]");
          tol.frame_pixel_threshold = static_cast<int>(x);
        } else
          throw CompareInputError(where(v) + "frames." + std::string(k.str()) +
                                  ": unknown key (mean_abs_diff, pixel_threshold, pixel_share)");
      }
    } else {
      throw CompareInputError(where(node) + s + ": unknown table (metrics, crack_tip, load_displacement, frames)");
    }
  }
  return tol;
}

CompareResult compare_runs(const fs::path& run, const fs::path& reference, const CompareTolerances& tol,
                           const fs::path& report_dir, const PngCodec& png) {
  for (const fs::path& d : {run, reference}) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw CompareInputError(d.string() + ": not a run directory");
  }
  CompareResult result;
  result.report = {{"run", run.string()}, {"reference", reference.string()}};
  Outcome out{result};
  std::error_code ec;
  fs::create_directories(report_dir, ec);
  if (ec) throw CompareInputError(report_dir.string() + ": " + ec.message());
  // Old diff images would otherwise pass for this comparison's.
  for (const auto& e : fs::directory_iterator(report_dir, ec))
    if (e.path().filename().string().rfind("diff_frame_", 0) == 0) fs::remove(e.path(), ec);
  compare_summary(run, reference, tol, out);
  compare_crack_tip(run, reference, tol, out);
  compare_load(run, reference, tol, out);
  compare_frames(run, reference, tol, report_dir, png, out);
  result.report["within_tolerance"] = result.within_tolerance;
  result.report["failures"] = result.failures;
  result.markdown = markdown(result, run, reference);
  std::ofstream(report_dir / "report.json") << result.report.dump(2) << "\n";
  std::ofstream(report_dir / "report.md") << result.markdown;
  return result;
}

}  // namespace hlpm::io
