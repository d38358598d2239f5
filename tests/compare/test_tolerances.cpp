// hlpm compare at the edges of its tolerances: each limit is probed with a change just inside
// it (must pass) and one just outside (must fail), so that a limit computed wrongly, from the
// wrong value or with < for <=, shows; and a reference compared with itself must report that
// it compared every metric, tip row, load column and frame, each with no difference.
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "render/png_io.hpp"
#include "compare_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace hlpm::test;
using nlohmann::json;

namespace {

// A fresh copy of a reference to edit, one per probe.
struct Probe {
  TempDir tmp;
  fs::path run;
  fs::path ref;
  Probe(const std::string& tag, const std::string& v)
      : tmp("tol-" + tag), run(tmp.path / "run"), ref(reference(v)) {
    fs::copy(ref, run, fs::copy_options::recursive);
  }
  // Compares with a copy of the reference, to edit too, instead of the reference itself.
  void own_reference() {
    fs::copy(ref, tmp.path / "ref", fs::copy_options::recursive);
    ref = tmp.path / "ref";
  }
  // Leaves the frames out of both, for a probe of summary.json alone: half the time.
  void without_frames() {
    own_reference();
    fs::remove_all(run / "frames");
    fs::remove_all(ref / "frames");
  }
  int result(const std::string& extra = "") { return compare(run, ref, tmp.path, extra); }
  std::string out() const { return read_file(tmp.path / "stdout"); }
};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Table {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

Table read_table(const fs::path& p) {
  std::istringstream in(read_file(p));
  Table t;
  std::getline(in, t.header);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    t.rows.push_back(cells);
  }
  return t;
}

void write_table(const fs::path& p, const Table& t) {
  std::string s = t.header + "\n";
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) s += (i ? "," : "") + r[i];
    s += "\n";
  }
  write_file(p, s);
}

void set_metric(const fs::path& run, const std::string& key, const json& value) {
  json s = json::parse(read_file(run / "summary.json"));
  s[key] = value;
  write_file(run / "summary.json", s.dump(2));
}

double metric(const std::string& variant, const std::string& key) {
  return json::parse(read_file(reference(variant) / "summary.json"))[key].get<double>();
}

double spacing(const std::string& variant) {
  const std::string scene = read_file(reference(variant) / "scene.toml");
  const auto at = scene.find("spacing_cm = ");
  REQUIRE(at != std::string::npos);
  return std::stod(scene.substr(at + 13));
}

// hlpm compare's "%.6g" of a number, as its messages print it.
std::string num6(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Moves every tip of the run's crack_tip.csv by dy in y.
void shift_tips(const fs::path& run, double dy) {
  Table t = read_table(run / "crack_tip.csv");
  std::size_t moved = 0;
  for (auto& r : t.rows)
    if (!r[1].empty()) {
      r[2] = num(std::stod(r[2]) + dy);  // tip_y_cm
      ++moved;
    }
  REQUIRE(moved > 50);
  write_table(run / "crack_tip.csv", t);
}

// The times of the rows of dir's crack_tip.csv that have a tip.
std::vector<double> tip_times(const fs::path& dir) {
  std::vector<double> times;
  for (const auto& r : read_table(dir / "crack_tip.csv").rows)
    if (!r[1].empty()) times.push_back(std::stod(r[0]));
  return times;
}

// Clears the tip from `count` rows of the run's crack_tip.csv that have one, after the first
// `skip` of those.
void clear_tips(const fs::path& run, int skip, int count) {
  Table t = read_table(run / "crack_tip.csv");
  int seen = 0, cleared = 0;
  for (auto& r : t.rows)
    if (!r[1].empty() && ++seen > skip && cleared < count) {
      r[1].clear();
      r[2].clear();
      ++cleared;
    }
  REQUIRE(cleared == count);
  write_table(run / "crack_tip.csv", t);
}

// A tolerance file in the probe's directory, as the option that names it.
std::string tolerance_file(const Probe& p, const std::string& text) {
  write_file(p.tmp.path / "tol.toml", text);
  return "--tolerances " + (p.tmp.path / "tol.toml").string();
}

// The beam's tip cleared from its first k rows makes the run's initiation k samples late: the
// largest k whose delay is within tolerance_ms must pass and the next must fail, with the
// tolerance file of that text (none when empty).
void probe_initiation(double tolerance_ms, const std::string& file_text) {
  const std::vector<double> times = tip_times(reference("ci_beam_bare"));
  REQUIRE(times.size() > 10);
  int inside = 0;
  while (times[inside + 1] - times[0] <= tolerance_ms) ++inside;
  REQUIRE(inside >= 1);
  for (int late : {inside, inside + 1}) {
    INFO(late << " samples late: " << times[late] - times[0] << " ms, allowed " << tolerance_ms << " ms");
    Probe p("initiation", "ci_beam_bare");
    clear_tips(p.run, 0, late);
    CHECK(p.result(file_text.empty() ? "" : tolerance_file(p, file_text)) == (late == inside ? 0 : 1));
    if (late > inside) CHECK(p.out().find("crack_tip.csv: initiation at") != std::string::npos);
  }
}

const fs::path kFrame = "frames/frame_000001.png";

int frame_pixels() {
  const hlpm::render::Image ref = hlpm::render::read_png(reference("ci_plate_brittle") / kFrame);
  return ref.width * ref.height;
}

// Changes the first `count` pixels' red channel of the plate's frame 1 by `by`, away from the
// nearer end of 0..255.
void perturb_frame(const fs::path& run, int count, int by) {
  hlpm::render::Image img = hlpm::render::read_png(reference("ci_plate_brittle") / kFrame);
  for (int p = 0; p < count; ++p) {
    std::uint8_t& v = img.pixel(p % img.width, p / img.width)[0];
    v = static_cast<std::uint8_t>(v + by <= 255 ? v + by : v - by);
  }
  hlpm::render::write_png(run / kFrame, img);
}

}  // namespace

TEST_CASE("compare: a metric passes just inside abs + rel * |reference| and fails just outside", "[compare][tolerance]") {
  // broken_bonds: 2 bonds + 2% of the reference's 183 = 5.66 bonds.
  REQUIRE(metric("ci_plate_brittle", "broken_bonds") == 183);
  for (int add : {5, -5, 6, -6}) {
    INFO("broken_bonds + " << add);
    Probe p("bonds", "ci_plate_brittle");
    set_metric(p.run, "broken_bonds", 183 + add);
    CHECK(p.result() == (std::abs(add) <= 5 ? 0 : 1));
  }
  // peak_grip_force_N: 1% of the reference, no absolute part.
  const double force = metric("ci_plate_brittle", "peak_grip_force_N");
  for (double factor : {1.0099, 0.9901, 1.0101, 0.9899}) {
    INFO("peak_grip_force_N x " << factor);
    Probe p("force", "ci_plate_brittle");
    set_metric(p.run, "peak_grip_force_N", force * factor);
    CHECK(p.result() == (std::abs(factor - 1) < 0.01 ? 0 : 1));
  }
  // A metric with no entry of its own takes the default, 1e-9 + 1e-6 relative.
  const double c = metric("ci_plate_brittle", "longitudinal_wave_speed_m_per_s");
  for (double rel : {0.9e-6, 1.1e-6}) {
    INFO("longitudinal_wave_speed_m_per_s x (1 + " << rel << ")");
    Probe p("default", "ci_plate_brittle");
    set_metric(p.run, "longitudinal_wave_speed_m_per_s", c * (1 + rel));
    CHECK(p.result() == (rel < 1e-6 ? 0 : 1));
  }
  // Exactly at the limit passes: a tolerance file allows 5 bonds and nothing relative.
  {
    Probe p("edge", "ci_plate_brittle");
    write_file(p.tmp.path / "tol.toml", "[metrics.broken_bonds]\nabs = 5\nrel = 0\n");
    const std::string tol = "--tolerances " + (p.tmp.path / "tol.toml").string();
    set_metric(p.run, "broken_bonds", 188);
    CHECK(p.result(tol) == 0);
    set_metric(p.run, "broken_bonds", 189);
    CHECK(p.result(tol) == 1);
    CHECK(p.out().find("summary.json broken_bonds: 189 vs reference 183: differs by 6 (allowed 5)") != std::string::npos);
  }
}

TEST_CASE("compare: the crack tip passes within a quarter spacing and fails past it", "[compare][tolerance]") {
  // 0.25 r0 of the reference's own lattice: 0.05 cm on the plate's 0.2 cm, 0.025 cm on the
  // beam's 0.1 cm, so a limit that did not follow the spacing fails one of them.
  for (const auto& [variant, r0] : {std::pair{"ci_plate_brittle", 0.2}, std::pair{"ci_beam_bare", 0.1}}) {
    REQUIRE(spacing(variant) == r0);
    for (double share : {0.98, 1.02}) {
      const double dx = share * 0.25 * r0;
      INFO(variant << ": tip moved by " << dx << " cm");
      Probe p("tip", variant);
      shift_tips(p.run, dx);
      CHECK(p.result() == (share < 1 ? 0 : 1));
      if (share > 1) CHECK(p.out().find("(allowed " + num6(0.25 * r0) + " cm = 0.25 r0)") != std::string::npos);
    }
  }
}

TEST_CASE("compare: initiation passes just inside its tolerance and fails just outside", "[compare][tolerance]") {
  // The bare beam has no tip until its main crack starts. Clearing the tip from its first k
  // rows makes the run's initiation k samples late; the initiation tolerance is 0.02 ms, so
  // the largest k whose delay is within it must pass and the next must fail, whatever the
  // sample spacing (about 0.01 ms, set by the time step).
  probe_initiation(0.02, "");
}

TEST_CASE("compare: a tip missing from 3 later rows passes, from 4 fails", "[compare][tolerance]") {
  // Rows with a tip in one run only: as many as the initiation tolerance spans (0.02 ms of
  // 0.01 ms samples, rounded up to 3) are allowed.
  for (int gaps : {3, 4}) {
    INFO(gaps << " rows without their tip");
    Probe p("gaps", "ci_beam_bare");
    clear_tips(p.run, 20, gaps);
    CHECK(p.result() == (gaps == 3 ? 0 : 1));
    if (gaps == 4) CHECK(p.out().find("4 rows have a tip in one run only") != std::string::npos);
  }
}

TEST_CASE("compare: a load curve passes within 1% of its largest load and fails past it", "[compare][tolerance]") {
  const Table ref = read_table(reference("ci_beam_bare") / "load_displacement.csv");
  REQUIRE(ref.header.rfind("time_ms,load_displacement_cm,load_N,", 0) == 0);
  double peak = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < ref.rows.size(); ++i)
    if (std::abs(std::stod(ref.rows[i][2])) > peak) peak = std::abs(std::stod(ref.rows[i][2])), at = i;
  REQUIRE(peak > 0);
  // Moved at a row far from the peak: the limit is 1% of the column's largest value, not of
  // the row's own.
  const std::size_t row = at / 4;
  REQUIRE(std::abs(std::stod(ref.rows[row][2])) < 0.5 * peak);
  for (double share : {0.0099, 0.0101}) {
    INFO("load_N moved by " << share << " of its peak at row " << row);
    Probe p("load", "ci_beam_bare");
    Table t = read_table(p.run / "load_displacement.csv");
    t.rows[row][2] = num(std::stod(t.rows[row][2]) + share * peak);
    write_table(p.run / "load_displacement.csv", t);
    CHECK(p.result() == (share < 0.01 ? 0 : 1));
    if (share > 0.01) CHECK(p.out().find("load_displacement.csv load_N: deviates by") != std::string::npos);
  }
  {
    Probe p("load-rows", "ci_beam_bare");
    Table t = read_table(p.run / "load_displacement.csv");
    t.rows.pop_back();
    write_table(p.run / "load_displacement.csv", t);
    CHECK(p.result() == 1);
    CHECK(p.out().find("rows vs reference") != std::string::npos);
  }
}

TEST_CASE("compare: frames pass at the pixel threshold, share and mean limits and fail one past each",
          "[compare][tolerance]") {
  const int pixels = frame_pixels();
  // A pixel differs when a channel differs by more than 16: 200 pixels (0.15%, three times
  // the 0.05% allowed) by 16 pass, by 17 fail.
  for (int by : {16, 17}) {
    INFO("200 pixels by " << by);
    Probe p("threshold", "ci_plate_brittle");
    perturb_frame(p.run, 200, by);
    CHECK(p.result() == (by == 16 ? 0 : 1));
  }
  // 0.05% of the pixels may differ: 64 of 129,600 pass, 65 fail.
  REQUIRE(pixels == 480 * 270);
  const int allowed = static_cast<int>(0.0005 * pixels);
  for (int count : {allowed, allowed + 1}) {
    INFO(count << " pixels by 100");
    Probe p("share", "ci_plate_brittle");
    perturb_frame(p.run, count, 100);
    CHECK(p.result() == (count == allowed ? 0 : 1));
    if (count > allowed) CHECK(p.out().find("frames/frame_000001.png: mean abs difference") != std::string::npos);
  }
  // Mean difference per channel at most 0.5: 3 in one channel of half the pixels is exactly
  // 0.5 and passes, one pixel more fails; no pixel crosses the threshold.
  for (int count : {pixels / 2, pixels / 2 + 1}) {
    INFO(count << " pixels by 3");
    Probe p("mean", "ci_plate_brittle");
    perturb_frame(p.run, count, 3);
    CHECK(p.result() == (count == pixels / 2 ? 0 : 1));
  }
}

TEST_CASE("compare: counts, event times, speeds and balance errors pass at their default limits and fail past them",
          "[compare][tolerance]") {
  // The defaults as docs/verification.md states them, not as compare.cpp holds them: exact
  // counts; event times 0.02 ms; speeds 1 m/s + 5%; balance errors 1e-3 + 5%.
  struct Limit {
    const char* key;
    double abs, rel;
  };
  const Limit limits[] = {{"particles", 0, 0},
                          {"bonds", 0, 0},
                          {"step_changes", 0, 0},
                          {"crack_initiation_time_ms", 0.02, 0},
                          {"first_break_time_ms", 0.02, 0},
                          {"cut_through_time_ms", 0.02, 0},
                          {"grip_force_drop_time_ms", 0.02, 0},
                          {"mean_crack_speed_m_per_s", 1, 0.05},
                          {"max_crack_speed_m_per_s", 1, 0.05},
                          {"energy_balance_error", 1e-3, 0.05},
                          {"max_energy_balance_error", 1e-3, 0.05}};
  for (const Limit& l : limits) {
    const double ref = metric("ci_plate_brittle", l.key);
    const double allowed = l.abs + l.rel * std::abs(ref);
    // A count moves by whole units; any other value by 0.99 and 1.01 of its limit, either way.
    const std::vector<std::pair<double, bool>> moves =
        allowed == 0 ? std::vector<std::pair<double, bool>>{{0, true}, {1, false}, {-1, false}}
                     : std::vector<std::pair<double, bool>>{{0.99 * allowed, true},
                                                            {-0.99 * allowed, true},
                                                            {1.01 * allowed, false},
                                                            {-1.01 * allowed, false}};
    for (const auto& [by, passes] : moves) {
      INFO(l.key << " " << ref << " moved by " << by << " (allowed " << allowed << ")");
      Probe p("metric", "ci_plate_brittle");
      p.without_frames();
      if (allowed == 0) set_metric(p.run, l.key, static_cast<long long>(ref + by));
      else set_metric(p.run, l.key, ref + by);
      CHECK(p.result() == (passes ? 0 : 1));
      if (!passes) CHECK(p.out().find(std::string("summary.json ") + l.key + ":") != std::string::npos);
    }
  }
  // An event that happened in one run only differs whatever the tolerance.
  Probe p("never", "ci_plate_brittle");
  set_metric(p.run, "cut_through_time_ms", nullptr);
  CHECK(p.result() == 1);
  CHECK(p.out().find("summary.json cut_through_time_ms: null vs reference") != std::string::npos);
}

TEST_CASE("compare: a tolerance file's [metrics.default] and [crack_tip] move their limits to the file's values",
          "[compare][tolerance]") {
  // Every metric without an entry of its own: 1e-3 relative instead of 1e-6.
  const double c = metric("ci_plate_brittle", "longitudinal_wave_speed_m_per_s");
  for (double rel : {0.99e-3, 1.01e-3}) {
    INFO("longitudinal_wave_speed_m_per_s x (1 + " << rel << ") against [metrics.default] rel = 1e-3");
    Probe p("default-file", "ci_plate_brittle");
    p.without_frames();
    set_metric(p.run, "longitudinal_wave_speed_m_per_s", c * (1 + rel));
    CHECK(p.result(tolerance_file(p, "[metrics.default]\nabs = 0\nrel = 1e-3\n")) == (rel < 1e-3 ? 0 : 1));
  }
  // The tip at half a spacing of the beam's 0.1 cm lattice: 0.05 cm.
  for (double dx : {0.049, 0.051}) {
    INFO("tip moved by " << dx << " cm against tip_position_r0 = 0.5");
    Probe p("tip-file", "ci_beam_bare");
    shift_tips(p.run, dx);
    CHECK(p.result(tolerance_file(p, "[crack_tip]\ntip_position_r0 = 0.5\n")) == (dx < 0.05 ? 0 : 1));
  }
  // Initiation within 0.05 ms: 4 samples late pass, 5 fail.
  probe_initiation(0.05, "[crack_tip]\ninitiation_time_ms = 0.05\n");
}

TEST_CASE("compare: tip rows missing in one run are allowed as many as the initiation tolerance spans at the "
          "reference's own sample interval",
          "[compare][tolerance]") {
  // The beam's crack_tip.csv with every other row left out, in the run and the reference: rows
  // 0.02 ms apart, so the 0.02 ms tolerance spans one row and one more is allowed: 2 gaps
  // pass, 3 fail (at the recorded 0.01 ms, 3 pass: the case before).
  for (int gaps : {2, 3}) {
    INFO(gaps << " rows without their tip, rows about 0.02 ms apart");
    Probe p("gaps-interval", "ci_beam_bare");
    p.own_reference();
    for (const fs::path& dir : {p.run, p.ref}) {
      Table t = read_table(dir / "crack_tip.csv");
      Table thin{t.header, {}};
      for (std::size_t i = 0; i < t.rows.size(); i += 2) thin.rows.push_back(t.rows[i]);
      write_table(dir / "crack_tip.csv", thin);
    }
    const std::string second_row = read_table(p.run / "crack_tip.csv").rows[1][0];
    REQUIRE(std::stod(second_row) > 0.019);
    REQUIRE(std::stod(second_row) < 0.021);
    clear_tips(p.run, 20, gaps);
    CHECK(p.result() == (gaps == 2 ? 0 : 1));
  }
}

TEST_CASE("compare: a tolerance file's [load_displacement] and [frames] move their limits to the file's values",
          "[compare][tolerance]") {
  const Table ref = read_table(reference("ci_beam_bare") / "load_displacement.csv");
  double peak = 0;
  for (const auto& r : ref.rows) peak = std::max(peak, std::abs(std::stod(r[2])));
  REQUIRE(peak > 0);
  const std::size_t row = ref.rows.size() / 5;
  // rel: 2% of the column's largest |value|; abs with rel = 0: that many newtons.
  struct Case {
    const char* file;
    double limit;
  };
  for (const Case& c : {Case{"[load_displacement]\nrel = 0.02\n", 0.02 * peak},
                        Case{"[load_displacement]\nabs = 3.5\nrel = 0\n", 3.5}}) {
    for (double share : {0.99, 1.01}) {
      INFO("load_N moved by " << share << " of " << c.limit << " N against " << c.file);
      Probe p("load-file", "ci_beam_bare");
      Table t = read_table(p.run / "load_displacement.csv");
      t.rows[row][2] = num(std::stod(t.rows[row][2]) + share * c.limit);
      write_table(p.run / "load_displacement.csv", t);
      CHECK(p.result(tolerance_file(p, c.file)) == (share < 1 ? 0 : 1));
    }
  }
  const int pixels = frame_pixels();
  // A pixel differs past 32: 200 pixels by 32 pass, by 33 fail.
  for (int by : {32, 33}) {
    INFO("200 pixels by " << by << " against pixel_threshold = 32");
    Probe p("threshold-file", "ci_plate_brittle");
    perturb_frame(p.run, 200, by);
    CHECK(p.result(tolerance_file(p, "[frames]\npixel_threshold = 32\n")) == (by == 32 ? 0 : 1));
  }
  // 0.1% of the pixels may differ: 129 of 129,600 pass, 130 fail.
  const int allowed = static_cast<int>(0.001 * pixels);
  for (int count : {allowed, allowed + 1}) {
    INFO(count << " pixels by 100 against pixel_share = 0.001");
    Probe p("share-file", "ci_plate_brittle");
    perturb_frame(p.run, count, 100);
    CHECK(p.result(tolerance_file(p, "[frames]\npixel_share = 0.001\n")) == (count == allowed ? 0 : 1));
  }
  // A mean of 1.0: 6 in one channel of half the pixels is exactly 1.0, one pixel more fails.
  for (int count : {pixels / 2, pixels / 2 + 1}) {
    INFO(count << " pixels by 6 against mean_abs_diff = 1.0");
    Probe p("mean-file", "ci_plate_brittle");
    perturb_frame(p.run, count, 6);
    CHECK(p.result(tolerance_file(p, "[frames]\nmean_abs_diff = 1.0\n")) == (count == pixels / 2 ? 0 : 1));
  }
}

TEST_CASE("a reference compared with itself compares every part and finds no difference", "[compare]") {
  for (const std::string variant : {"ci_beam_bare", "ci_plate_brittle"}) {
    INFO(variant);
    TempDir tmp("cmp-self-" + variant);
    REQUIRE(compare(reference(variant), reference(variant), tmp.path) == 0);
    CHECK(read_file(tmp.path / "stdout").find("within tolerance") != std::string::npos);
    const json r = json::parse(read_file(tmp.path / "report/report.json"));
    CHECK(r["within_tolerance"] == true);
    CHECK(r["failures"].empty());
    // Every numeric metric of summary.json but the run's cost and thread count was compared.
    const json summary = json::parse(read_file(reference(variant) / "summary.json"));
    std::size_t numeric = 0;
    for (auto it = summary.begin(); it != summary.end(); ++it) {
      if (it->is_object())  // per-material counts, compared as "parent.child"
        for (const auto& v : *it) numeric += v.is_number() ? 1 : 0;
      else if (it->is_number() && it.key() != "wall_time_s" && it.key() != "particle_steps_per_s" &&
               it.key() != "peak_rss_mb" && it.key() != "threads")
        ++numeric;
    }
    std::size_t compared = 0;
    for (const auto& m : r["metrics"]) {
      INFO(m.dump());
      CHECK(m["ok"] == true);
      if (m.contains("difference")) {
        CHECK(m["difference"].get<double>() == 0);
        ++compared;
      }
    }
    CHECK(numeric > 15);
    CHECK(compared == numeric);
    const Table tips = read_table(reference(variant) / "crack_tip.csv");
    CHECK(r["crack_tip"]["rows_run"] == tips.rows.size());
    CHECK(r["crack_tip"]["max_tip_deviation_cm"] == 0.0);
    CHECK(r["crack_tip"]["rows_with_tip_in_one_only"] == 0);
    if (fs::exists(reference(variant) / "load_displacement.csv")) {
      const auto& cols = r["load_displacement"]["columns"];
      // Every column, time_ms too.
      const std::string header = read_table(reference(variant) / "load_displacement.csv").header;
      CHECK(cols.size() == static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1);
      for (const auto& c : cols) CHECK(c["max_deviation"] == 0.0);
    } else {
      CHECK(r["load_displacement"].is_null());
    }
    std::size_t frames = 0;
    for (const auto& e : fs::directory_iterator(reference(variant) / "frames"))
      frames += e.path().extension() == ".png" ? 1 : 0;
    REQUIRE(frames >= 3);
    REQUIRE(r["frames"].size() == frames);
    for (const auto& f : r["frames"]) {
      CHECK(f["mean_abs_diff"] == 0.0);
      CHECK(f["share_over_threshold"] == 0.0);
    }
  }
}
