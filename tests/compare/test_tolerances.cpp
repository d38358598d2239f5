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
  std::string variant;
  Probe(const std::string& tag, const std::string& v) : tmp("tol-" + tag), run(tmp.path / "run"), variant(v) {
    fs::copy(reference(v), run, fs::copy_options::recursive);
  }
  int result(const std::string& extra = "") { return compare(run, reference(variant), tmp.path, extra); }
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
  // 0.25 r0 = 0.05 cm on the plate's 0.2 cm lattice.
  for (double dx : {0.049, 0.051}) {
    INFO("tip moved by " << dx << " cm");
    Probe p("tip", "ci_plate_brittle");
    Table t = read_table(p.run / "crack_tip.csv");
    std::size_t moved = 0;
    for (auto& r : t.rows)
      if (!r[1].empty()) {
        r[2] = num(std::stod(r[2]) + dx);  // tip_y_cm
        ++moved;
      }
    REQUIRE(moved > 100);
    write_table(p.run / "crack_tip.csv", t);
    CHECK(p.result() == (dx < 0.05 ? 0 : 1));
  }
}

TEST_CASE("compare: initiation passes just inside its tolerance and fails just outside", "[compare][tolerance]") {
  // The bare beam has no tip until its main crack starts. Clearing the tip from its first k
  // rows makes the run's initiation k samples late; the initiation tolerance is 0.02 ms, so
  // the largest k whose delay is within it must pass and the next must fail, whatever the
  // sample spacing (about 0.01 ms, set by the time step).
  const Table ref = read_table(reference("ci_beam_bare") / "crack_tip.csv");
  std::vector<double> tip_times;
  for (const auto& r : ref.rows)
    if (!r[1].empty()) tip_times.push_back(std::stod(r[0]));
  REQUIRE(tip_times.size() > 4);
  int inside = 0;
  while (tip_times[inside + 1] - tip_times[0] <= 0.02) ++inside;
  REQUIRE(inside >= 1);
  for (int late : {inside, inside + 1}) {
    INFO(late << " samples late: " << tip_times[late] - tip_times[0] << " ms");
    Probe p("initiation", "ci_beam_bare");
    Table t = read_table(p.run / "crack_tip.csv");
    int cleared = 0;
    for (auto& r : t.rows)
      if (!r[1].empty() && cleared < late) {
        r[1].clear();
        r[2].clear();
        ++cleared;
      }
    REQUIRE(cleared == late);
    write_table(p.run / "crack_tip.csv", t);
    CHECK(p.result() == (late == inside ? 0 : 1));
    if (late > inside) CHECK(p.out().find("crack_tip.csv: initiation at") != std::string::npos);
  }
}

TEST_CASE("compare: a tip missing from 3 later rows passes, from 4 fails", "[compare][tolerance]") {
  // Rows with a tip in one run only: as many as the initiation tolerance spans (0.02 ms of
  // 0.01 ms samples, rounded up to 3) are allowed.
  for (int gaps : {3, 4}) {
    INFO(gaps << " rows without their tip");
    Probe p("gaps", "ci_beam_bare");
    Table t = read_table(p.run / "crack_tip.csv");
    int seen = 0, cleared = 0;
    for (auto& r : t.rows)
      if (!r[1].empty() && ++seen > 20 && cleared < gaps) {
        r[1].clear();
        r[2].clear();
        ++cleared;
      }
    REQUIRE(cleared == gaps);
    write_table(p.run / "crack_tip.csv", t);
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
  const fs::path name = "frames/frame_000001.png";
  const hlpm::render::Image ref = hlpm::render::read_png(reference("ci_plate_brittle") / name);
  const int pixels = ref.width * ref.height;
  // Changes the first `count` pixels' red channel by `by`, away from the nearer end of 0..255.
  auto perturb = [&](const fs::path& run, int count, int by) {
    hlpm::render::Image img = ref;
    for (int p = 0; p < count; ++p) {
      std::uint8_t& v = img.pixel(p % ref.width, p / ref.width)[0];
      v = static_cast<std::uint8_t>(v + by <= 255 ? v + by : v - by);
    }
    hlpm::render::write_png(run / name, img);
  };
  // A pixel differs when a channel differs by more than 16: 200 pixels (0.15%, three times
  // the 0.05% allowed) by 16 pass, by 17 fail.
  for (int by : {16, 17}) {
    INFO("200 pixels by " << by);
    Probe p("threshold", "ci_plate_brittle");
    perturb(p.run, 200, by);
    CHECK(p.result() == (by == 16 ? 0 : 1));
  }
  // 0.05% of the pixels may differ: 64 of 129,600 pass, 65 fail.
  REQUIRE(pixels == 480 * 270);
  const int allowed = static_cast<int>(0.0005 * pixels);
  for (int count : {allowed, allowed + 1}) {
    INFO(count << " pixels by 100");
    Probe p("share", "ci_plate_brittle");
    perturb(p.run, count, 100);
    CHECK(p.result() == (count == allowed ? 0 : 1));
    if (count > allowed) CHECK(p.out().find("frames/frame_000001.png: mean abs difference") != std::string::npos);
  }
  // Mean difference per channel at most 0.5: 3 in one channel of half the pixels is exactly
  // 0.5 and passes, one pixel more fails; no pixel crosses the threshold.
  for (int count : {pixels / 2, pixels / 2 + 1}) {
    INFO(count << " pixels by 3");
    Probe p("mean", "ci_plate_brittle");
    perturb(p.run, count, 3);
    CHECK(p.result() == (count == pixels / 2 ? 0 : 1));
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
