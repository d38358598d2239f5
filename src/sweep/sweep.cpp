#include "sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "io/csv_writer.hpp"
#include "io/gnuplot.hpp"
#include "io/run_directory.hpp"
#include "sweep/report.hpp"

namespace hlpm::sweep {

namespace fs = std::filesystem;

namespace {

// A value as it appears in a run's name: short, and the same for the same double.
std::string id_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

// grip.top.velocity_cm_s[1] -> grip.top.velocity_cm_s.1: a name without shell metacharacters.
std::string id_key(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '[') out.push_back('.');
    else if (c != ']') out.push_back(c);
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  parts.push_back(cur);
  return parts;
}

std::string element_names(const toml::array& arr) {
  std::string names;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const toml::table* t = arr[i].as_table();
    std::string label = "[" + std::to_string(i) + "]";
    if (t) {
      if (auto n = (*t)["name"].value<std::string>()) label += " name \"" + *n + "\"";
      else if (auto e = (*t)["edge"].value<std::string>()) label += " edge \"" + *e + "\"";
    }
    names += (i ? ", " : "") + label;
  }
  return names;
}

// The element of an array of tables that a path segment names: its index, or the one element
// whose name (or, failing that, edge) is the segment.
toml::table& element(toml::array& arr, const std::string& seg, const std::string& key, const std::string& where) {
  if (!seg.empty() && std::all_of(seg.begin(), seg.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const std::size_t i = std::stoul(seg);
    if (i >= arr.size())
      throw std::invalid_argument(key + ": [[" + where + "]] has " + std::to_string(arr.size()) +
                                  " elements (index from 0)");
    return *arr[i].as_table();
  }
  for (const char* field : {"name", "edge"}) {
    toml::table* found = nullptr;
    int count = 0;
    for (auto& n : arr) {
      toml::table* t = n.as_table();
      if (t && (*t)[field].value<std::string>() == seg) {
        found = t;
        ++count;
      }
    }
    if (count > 1)
      throw std::invalid_argument(key + ": several [[" + where + "]] have " + field + " \"" + seg +
                                  "\": name one by its index (" + element_names(arr) + ")");
    if (found) return *found;
  }
  throw std::invalid_argument(key + ": no [[" + where + "]] named \"" + seg + "\" (the scene has " +
                              element_names(arr) + ")");
}

// Whole numbers are written as TOML integers, so a key that wants a whole number (rows,
// above_row) reads as one.
void assign(toml::table& t, const std::string& leaf, double v) {
  if (v == std::floor(v) && std::fabs(v) < 9e15) t.insert_or_assign(leaf, static_cast<std::int64_t>(v));
  else t.insert_or_assign(leaf, v);
}

void set_key(toml::table& root, const std::string& key, double value) {
  std::string path = key;
  std::optional<std::size_t> component;
  if (!path.empty() && path.back() == ']') {
    const auto open = path.rfind('[');
    const std::string idx = open == std::string::npos ? "" : path.substr(open + 1, path.size() - open - 2);
    if (idx != "0" && idx != "1") throw std::invalid_argument(key + ": a pair's component is [0] or [1]");
    component = static_cast<std::size_t>(idx[0] - '0');
    path = path.substr(0, open);
  }
  const std::vector<std::string> segs = split(path, '.');
  for (const std::string& s : segs)
    if (s.empty()) throw std::invalid_argument(key + ": an empty name in the key (TABLE.KEY, e.g. time.end_ms)");
  toml::table* t = &root;
  std::string where;
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    const std::string& seg = segs[i];
    where += (where.empty() ? "" : ".") + seg;
    toml::node* n = t->get(seg);
    if (!n) {
      // A table the scene leaves out takes its defaults; the loader rejects a misspelt one.
      t->insert_or_assign(seg, toml::table{});
      t = t->get(seg)->as_table();
    } else if (n->is_table()) {
      t = n->as_table();
    } else if (n->is_array_of_tables()) {
      if (i + 2 >= segs.size())
        throw std::invalid_argument(key + ": [[" + where + "]] is an array of tables: name an element, " + where +
                                    ".NAME." + segs.back() + " (" + element_names(*n->as_array()) + ")");
      t = &element(*n->as_array(), segs[++i], key, where);
      where += "." + segs[i];
    } else {
      throw std::invalid_argument(key + ": " + where + " is a value, not a table");
    }
  }
  const std::string& leaf = segs.back();
  toml::node* n = t->get(leaf);
  if (component) {
    toml::array* arr = n ? n->as_array() : nullptr;
    if (!arr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
      throw std::invalid_argument(key + ": [" + std::to_string(*component) +
                                  "] needs a pair the scene gives (" + path + " = [a, b])");
    const double other = (*arr)[1 - *component].value<double>().value_or(0.0);
    toml::array pair;
    for (std::size_t c = 0; c < 2; ++c) {
      const double v = c == *component ? value : other;
      if (v == std::floor(v) && std::fabs(v) < 9e15) pair.push_back(static_cast<std::int64_t>(v));
      else pair.push_back(v);
    }
    t->insert_or_assign(leaf, std::move(pair));
    return;
  }
  if (n && n->is_array())
    throw std::invalid_argument(key + ": a pair: set one component, " + key + "[0] or " + key + "[1]");
  if (n && !n->is_number())
    throw std::invalid_argument(key + ": " + std::string(n->is_string() ? "a string" : n->is_boolean() ? "a boolean" : "a table") +
                                ", not a number");
  assign(*t, leaf, value);
}

// Every material's [material.disorder] seed.
void set_seed(toml::table& root, int seed) {
  int count = 0;
  if (toml::array* mats = root["material"].as_array())
    for (auto& m : *mats)
      if (toml::table* mt = m.as_table())
        if (toml::table* d = (*mt)["disorder"].as_table()) {
          d->insert_or_assign("seed", static_cast<std::int64_t>(seed));
          ++count;
        }
  if (count == 0)
    throw std::invalid_argument("--seeds: no material has a [material.disorder] table; every seed would run the same scene");
}

std::string csv_cell(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }

struct Stats {
  std::size_t n = 0;
  double mean = 0, sd = 0, min = 0, max = 0;
};

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

}  // namespace

std::pair<std::string, std::vector<double>> parse_set(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(text + ": KEY=V1,V2,... (e.g. material.brittle.p=3,5,7)");
  const std::string key = text.substr(0, eq);
  std::vector<double> values;
  for (const std::string& v : split(text.substr(eq + 1), ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (v.empty() || used != v.size() || !std::isfinite(x))
      throw std::invalid_argument(key + ": \"" + v + "\": not a number (values are comma-separated numbers)");
    if (std::find(values.begin(), values.end(), x) != values.end())
      throw std::invalid_argument(key + ": " + v + " is given twice");
    values.push_back(x);
  }
  return {key, values};
}

std::vector<Point> plan_points(const std::vector<Axis>& axes, bool zip, int seeds) {
  std::vector<std::vector<std::size_t>> steps;  // per point, each axis's step
  if (axes.empty()) {
    steps.push_back({});
  } else if (zip) {
    const std::size_t n = axes[0].values[0].size();
    for (const Axis& a : axes)
      if (a.values[0].size() != n)
        throw std::invalid_argument("--zip: every --set needs as many values (" + axes[0].keys[0] + " has " +
                                    std::to_string(n) + ", " + a.keys[0] + " " + std::to_string(a.values[0].size()) + ")");
    for (std::size_t i = 0; i < n; ++i) steps.push_back(std::vector<std::size_t>(axes.size(), i));
  } else {
    // An odometer, the last axis fastest.
    std::vector<std::size_t> idx(axes.size(), 0);
    bool more = true;
    while (more) {
      steps.push_back(idx);
      more = false;
      for (std::size_t a = axes.size(); a-- > 0;) {
        if (++idx[a] < axes[a].values[0].size()) {
          more = true;
          break;
        }
        idx[a] = 0;
      }
    }
  }
  std::vector<Point> points;
  for (const auto& st : steps) {
    Point base;
    for (std::size_t a = 0; a < axes.size(); ++a)
      for (std::size_t k = 0; k < axes[a].keys.size(); ++k) {
        const double v = axes[a].values[k][st[a]];
        base.settings.push_back({axes[a].keys[k], v});
        if (!base.id.empty()) base.id.push_back('_');
        base.id.append(id_key(axes[a].keys[k])).append("=").append(id_number(v));
      }
    if (base.id.empty()) base.id = "base";
    if (seeds <= 0) {
      points.push_back(base);
      continue;
    }
    for (int s = 1; s <= seeds; ++s) {
      Point p = base;
      p.seed = s;
      p.id = axes.empty() ? std::string() : base.id;
      if (!p.id.empty()) p.id.push_back('_');
      p.id.append("seed=").append(std::to_string(s));
      points.push_back(p);
    }
  }
  return points;
}

std::string point_scene_text(const std::string& base_text, const std::string& base_path, const Point& point) {
  toml::table root;
  try {
    root = toml::parse(base_text, base_path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(base_path + ": not TOML: " + std::string(e.description()));
  }
  std::string head = "# hlpm sweep: " + base_path + " with";
  for (const Setting& s : point.settings) {
    set_key(root, s.key, s.value);
    head += " " + s.key + " = " + id_number(s.value);
  }
  if (point.seed) {
    set_seed(root, *point.seed);
    head += " disorder.seed = " + std::to_string(*point.seed);
  }
  std::ostringstream out;
  out << head << "\n" << toml::toml_formatter(root) << "\n";
  return out.str();
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names{
      "crack_initiation_time_ms", "first_break_time_ms",     "cut_through_time_ms",     "grip_force_drop_time_ms",
      "mean_crack_speed_m_per_s", "max_crack_speed_m_per_s", "mean_speed_over_rayleigh", "rayleigh_speed_m_per_s",
      "roughness_cm",             "microcracks_max",         "broken_bonds",            "final_length_projected_cm",
      "peak_grip_force_N",        "peak_load_N",             "max_energy_balance_error", "end_time_ms",
      "steps"};
  return names;
}

RunRecord read_run(const fs::path& run_dir) {
  RunRecord r;
  r.metrics.assign(metric_names().size(), std::nullopt);
  const std::string text = read_text_file(run_dir / "summary.json");
  if (text.empty()) {
    r.status = "missing";
    return r;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception&) {
    r.status = "unreadable";
    return r;
  }
  r.status = j.value("status", std::string("unknown"));
  r.wall_time_s = j.value("wall_time_s", 0.0);
  auto number = [&](const std::string& k) -> std::optional<double> {
    if (!j.contains(k) || !j[k].is_number()) return std::nullopt;
    return j[k].get<double>();
  };
  const auto& names = metric_names();
  for (std::size_t m = 0; m < names.size(); ++m) {
    if (names[m] == "mean_speed_over_rayleigh") {
      const auto v = number("mean_crack_speed_m_per_s"), c = number("rayleigh_speed_m_per_s");
      if (v && c && *c > 0) r.metrics[m] = *v / *c;
    } else {
      r.metrics[m] = number(names[m]);
    }
  }
  return r;
}

bool needs_run(const fs::path& dir, const Point& point) {
  const fs::path run = dir / "runs" / point.id;
  const RunRecord r = read_run(run);
  if (r.status != "completed" && r.status != "failed") return true;
  return read_text_file(run / "scene.toml") != read_text_file(dir / "scenes" / (point.id + ".toml"));
}

nlohmann::ordered_json plan_json(const std::string& scene_path, const std::vector<Axis>& axes, bool zip, int seeds,
                                 const std::vector<Point>& points) {
  nlohmann::ordered_json j;
  j["scene"] = scene_path;
  j["zip"] = zip;
  j["seeds"] = seeds;
  j["axes"] = nlohmann::ordered_json::array();
  for (const Axis& a : axes) j["axes"].push_back({{"keys", a.keys}, {"values", a.values}});
  j["points"] = nlohmann::ordered_json::array();
  for (const Point& p : points) {
    nlohmann::ordered_json pj;
    pj["id"] = p.id;
    nlohmann::ordered_json set = nlohmann::ordered_json::object();
    for (const Setting& s : p.settings) set[s.key] = s.value;
    pj["set"] = set;
    pj["seed"] = p.seed ? nlohmann::ordered_json(*p.seed) : nlohmann::ordered_json(nullptr);
    j["points"].push_back(pj);
  }
  return j;
}

Plan plan_from_json(const nlohmann::json& j) {
  Plan p;
  p.scene_path = j.at("scene").get<std::string>();
  p.zip = j.at("zip").get<bool>();
  p.seeds = j.at("seeds").get<int>();
  for (const auto& a : j.at("axes"))
    p.axes.push_back({a.at("keys").get<std::vector<std::string>>(), a.at("values").get<std::vector<std::vector<double>>>()});
  // The points are planned again, in the same order, and checked against the file's.
  p.points = plan_points(p.axes, p.zip, p.seeds);
  const auto& listed = j.at("points");
  if (listed.size() != p.points.size()) throw std::runtime_error("sweep.json: its points do not match its axes");
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (listed[i].at("id").get<std::string>() != p.points[i].id)
      throw std::runtime_error("sweep.json: point " + std::to_string(i) + " is not " + p.points[i].id);
  return p;
}

namespace {

// The runs of a plan and their groups: the points that differ only in their seed, in plan order.
struct Collection {
  const Plan& plan;
  std::vector<RunRecord> records;
  std::size_t per = 1, groups = 0;
  std::vector<std::vector<std::size_t>> steps;  // each group's step on each axis

  Collection(const fs::path& dir, const Plan& p) : plan(p) {
    for (const Point& pt : plan.points) records.push_back(read_run(dir / "runs" / pt.id));
    per = plan.seeds > 0 ? static_cast<std::size_t>(plan.seeds) : 1;
    groups = plan.points.size() / per;
    // Each group's step on each axis, from its first point's settings.
    steps.resize(groups);
    for (std::size_t g = 0; g < groups; ++g) {
      const Point& pt = plan.points[g * per];
      std::size_t k = 0;
      for (const Axis& a : plan.axes) {
        const auto& vals = a.values[0];
        steps[g].push_back(static_cast<std::size_t>(std::find(vals.begin(), vals.end(), pt.settings[k].value) - vals.begin()));
        k += a.keys.size();
      }
    }
  }

  Stats group_stats(std::size_t g, std::size_t m) const {
    std::vector<double> v;
    for (std::size_t s = 0; s < per; ++s) {
      const RunRecord& r = records[g * per + s];
      if (r.status == "completed" && r.metrics[m]) v.push_back(*r.metrics[m]);
    }
    return stats_of(v);
  }
};

// sweep.csv: nothing in it depends on the clock or the machine.
report::Table sweep_table(const Collection& c) {
  report::Table t;
  t.header = {"run"};
  for (const Axis& a : c.plan.axes)
    for (const std::string& k : a.keys) t.header.push_back(k);
  if (c.plan.seeds > 0) t.header.emplace_back("seed");
  t.header.emplace_back("status");
  for (const std::string& m : metric_names()) t.header.push_back(m);
  for (std::size_t i = 0; i < c.plan.points.size(); ++i) {
    const Point& p = c.plan.points[i];
    std::vector<std::string> row{p.id};
    for (const Setting& s : p.settings) row.push_back(format_number(s.value));
    if (c.plan.seeds > 0) row.push_back(std::to_string(*p.seed));
    row.push_back(c.records[i].status);
    for (const auto& v : c.records[i].metrics) row.push_back(csv_cell(v));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// The data file of metric m against key k of axis a: a block a series, the groups that share
// every other axis's step (zipped axes step together: one series). Returns the series' titles,
// and whether any point has a value.
bool axis_data(const Collection& c, std::size_t a, std::size_t k, std::size_t m, report::DataFile& dat,
               std::vector<std::string>& titles) {
  const Plan& plan = c.plan;
  const Axis& axis = plan.axes[a];
  const std::string& name = metric_names()[m];
  std::map<std::vector<std::size_t>, std::vector<std::size_t>> series;
  for (std::size_t g = 0; g < c.groups; ++g) {
    auto other = plan.zip ? std::vector<std::size_t>{} : c.steps[g];
    if (!plan.zip) other.erase(other.begin() + static_cast<long>(a));
    series[other].push_back(g);
  }
  dat.comment = axis.keys[k] + " mean sd min max n (" + name + ", over seeds)";
  bool any = false;
  for (const auto& [other, gs] : series) {
    std::string title;
    for (std::size_t b = 0, oa = 0; b < plan.axes.size() && !plan.zip; ++b) {
      if (b == a) continue;
      if (plan.axes[b].values[0].size() < 2) {
        ++oa;
        continue;
      }
      title += (title.empty() ? "" : ", ") + plan.axes[b].keys[0] + " = " + id_number(plan.axes[b].values[0][other[oa++]]);
    }
    titles.push_back(title.empty() ? name : title);
    dat.blocks.emplace_back();
    for (std::size_t g : gs) {
      const Stats s = c.group_stats(g, m);
      std::string line = format_number(axis.values[k][c.steps[g][a]]) + ' ';
      if (s.n == 0) {
        dat.blocks.back().push_back(line + "NaN NaN NaN NaN 0");
        continue;
      }
      any = true;
      dat.blocks.back().push_back(line + format_number(s.mean) + ' ' + format_number(s.sd) + ' ' + format_number(s.min) +
                                  ' ' + format_number(s.max) + ' ' + std::to_string(s.n));
    }
  }
  return any;
}

// plots/*.dat and sweep.gp's text: each metric against each swept key with its values; the PNGs
// it draws into pngs.
std::string sweep_plots(const fs::path& dir, const Collection& c, std::vector<std::string>& pngs) {
  const auto& names = metric_names();
  fs::create_directories(dir / "plots");
  std::string gp = gnuplot_preamble("sweep.gp") +
                   "set grid\nset key top left box opaque\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
  for (std::size_t a = 0; a < c.plan.axes.size(); ++a) {
    const Axis& axis = c.plan.axes[a];
    if (axis.values[0].size() < 2) continue;  // a key held at one value is no axis to plot against
    for (std::size_t k = 0; k < axis.keys.size(); ++k)
      for (std::size_t m = 0; m < names.size(); ++m) {
        const std::string base = names[m] + "__" + id_key(axis.keys[k]);
        report::DataFile dat;
        std::vector<std::string> titles;
        const bool any = axis_data(c, a, k, m, dat, titles);
        write_file_atomically(dir / "plots" / (base + ".dat"), dat.text());
        if (!any) continue;
        pngs.push_back("plots/" + base + ".png");
        std::vector<std::string> parts;
        for (std::size_t s = 0; s < titles.size(); ++s)
          parts.push_back(report::series("plots/" + base + ".dat", "index " + std::to_string(s) +
                                                                       " using 1:2:3 with yerrorlines title " +
                                                                       gnuplot_quoted(titles[s])));
        gp += "set output " + gnuplot_quoted(pngs.back()) + "\nset xlabel " + gnuplot_quoted(axis.keys[k]) +
              "\nset ylabel " +
              gnuplot_quoted(names[m] + (c.per > 1 ? " (mean, bars: sd over " + std::to_string(c.per) + " seeds)" : "")) +
              "\n" + report::plot_command(parts) + "\n";
      }
  }
  return gp;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// sweep.md: what was swept, what came of each run, the means over seeds.
std::string sweep_md(const Collection& c) {
  const Plan& plan = c.plan;
  const auto& names = metric_names();
  std::ostringstream md;
  md << "# Sweep of " << plan.scene_path << "\n\n";
  for (const Axis& a : plan.axes) {
    md << "- ";
    for (std::size_t k = 0; k < a.keys.size(); ++k) {
      md << (k ? " with `" : "`") << a.keys[k] << "` =";
      for (double v : a.values[k]) md << ' ' << id_number(v);
    }
    md << "\n";
  }
  std::map<std::string, int> counts;
  double wall_sum = 0;
  for (const RunRecord& r : c.records) {
    ++counts[r.status];
    wall_sum += r.wall_time_s;
  }
  md << "- " << (plan.zip ? "zipped" : "product") << ", " << plan.points.size() << " runs";
  if (plan.seeds > 0) md << " (" << plan.seeds << " disorder seeds each)";
  md << "\n- runs by status:";
  for (const auto& [status, n] : counts) md << ' ' << status << ' ' << n;
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f", wall_sum);
  md << "\n- the runs' own wall times sum to " << wall << " s\n\n## Runs\n\n";
  const std::vector<std::string> shown{"crack_initiation_time_ms", "mean_crack_speed_m_per_s", "mean_speed_over_rayleigh",
                                       "roughness_cm", "microcracks_max", "broken_bonds"};
  std::vector<std::size_t> shown_idx;
  for (const auto& s : shown) shown_idx.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), s) - names.begin()));
  report::Table runs{{"run", "status"}, {}};
  runs.header.insert(runs.header.end(), shown.begin(), shown.end());
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    std::vector<std::string> row{plan.points[i].id, c.records[i].status};
    for (std::size_t m : shown_idx) row.push_back(c.records[i].metrics[m] ? short_number(*c.records[i].metrics[m]) : "");
    runs.rows.push_back(std::move(row));
  }
  md << runs.markdown();
  if (c.per > 1) {
    report::Table means{{"point"}, {}};
    means.header.insert(means.header.end(), shown.begin(), shown.end());
    for (std::size_t g = 0; g < c.groups; ++g) {
      const std::string& id = plan.points[g * c.per].id;
      std::vector<std::string> row{id.substr(0, id.rfind("seed="))};
      for (std::size_t m : shown_idx) {
        const Stats s = c.group_stats(g, m);
        row.push_back(s.n ? short_number(s.mean) + " (" + short_number(s.sd) + ")" : "");
      }
      means.rows.push_back(std::move(row));
    }
    md << "\n## Means over seeds (sd)\n\n" << means.markdown();
  }
  md << "\nThe table with every metric: `sweep.csv`. Plots (each metric against each swept key";
  md << (c.per > 1 ? ", mean and sd over seeds" : "") << "): `plots/`, drawn by `gnuplot sweep.gp`.\n";
  return md.str();
}

}  // namespace

std::string collect(const fs::path& dir, const Plan& plan) {
  const Collection c(dir, plan);
  write_file_atomically(dir / "sweep.csv", sweep_table(c).csv());
  std::vector<std::string> pngs;
  write_file_atomically(dir / "sweep.gp", sweep_plots(dir, c, pngs));
  write_file_atomically(dir / "sweep.md", sweep_md(c));
  if (pngs.empty()) return "";
  return report::draw(dir, "sweep.gp", pngs, "; sweep.csv and sweep.md are written, the plots are not");
}

std::vector<std::string> run_argv(const std::string& hlpm, const fs::path& dir, const Point& point, int threads) {
  return {hlpm,    "run",   (dir / "scenes" / (point.id + ".toml")).string(), "--out", (dir / "runs" / point.id).string(),
          "--force", "--quiet", "--threads", std::to_string(threads)};
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::string("/._-=+,:@").find(c) != std::string::npos;
    });
    if (!line.empty()) line += ' ';
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (char c : a) {
      if (c == '\'') line += "'\\''";
      else line += c;
    }
    line += '\'';
  }
  return line;
}

std::string slurm_script(const fs::path& dir, const std::string& name, std::size_t lines, int threads) {
  const std::string jobs = shell_line({(dir / "jobs.txt").string()});
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# Written by hlpm sweep: a job array over jobs.txt, one point a task. Submit with\n"
       "#   sbatch " << shell_line({(dir / "sweep.slurm").string()}) << "\n"
       "# and gather the table when all are done with\n"
       "#   hlpm sweep --collect " << shell_line({dir.string()}) << "\n"
       "#SBATCH --job-name=" << shell_line({"hlpm-sweep-" + name}) << "\n";
  if (lines > 0) s << "#SBATCH --array=1-" << lines << "\n";
  else s << "# jobs.txt is empty: every point is done; there is nothing to submit.\n";
  s << "#SBATCH --ntasks=1\n"
       "#SBATCH --cpus-per-task=" << threads << "\n"
       "#SBATCH --output=" << (dir / "logs" / "slurm-%A_%a.log").string() << "\n"
       "set -euo pipefail\n"
       ": \"${SLURM_ARRAY_TASK_ID:?run as a Slurm array task (sbatch), or set SLURM_ARRAY_TASK_ID=LINE}\"\n"
       "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << jobs << ")\n"
       "if [ -z \"$line\" ]; then\n"
       "  echo \"hlpm sweep: no line ${SLURM_ARRAY_TASK_ID} in \"" << jobs << " >&2\n"
       "  exit 2\n"
       "fi\n"
       "eval \"$line\"\n";
  return s.str();
}

}  // namespace hlpm::sweep
