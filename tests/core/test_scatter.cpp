// Scatter of bond strength (docs/model.md 3.6): the draws' distributions, their independence
// of everything but (seed, slot), the scene keys, and a material without it left as it was.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "../support.hpp"
#include "core/axial_bonds.hpp"
#include "core/bond_scatter.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

struct Moments {
  double mean = 0, sd = 0, min = 1e300, lag1 = 0;
};

Moments moments(const BondScatter& s, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scatter_factor(s, static_cast<int>(i % 3), i / 3);
  Moments m;
  for (double x : v) {
    m.mean += x;
    m.min = std::min(m.min, x);
  }
  m.mean /= static_cast<double>(n);
  double ss = 0, c = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ss += (v[i] - m.mean) * (v[i] - m.mean);
    if (i + 1 < n) c += (v[i] - m.mean) * (v[i + 1] - m.mean);
  }
  m.sd = std::sqrt(ss / static_cast<double>(n - 1));
  m.lag1 = c / ss;
  return m;
}

std::string with_disorder(const std::string& scene, const std::string& table) {
  std::string text = read_file(source_dir() + "/tests/data/" + scene);
  const std::string at = "density_g_cm3 = 2.0\n";
  text.replace(text.find(at), at.size(), at + "\n[material.disorder]\n" + table);
  return text;
}

std::vector<const AxialBonds*> bond_effects(const Simulation& sim) {
  std::vector<const AxialBonds*> out;
  for (const auto& e : sim.effects())
    if (const auto* b = dynamic_cast<const AxialBonds*>(e.get())) out.push_back(b);
  return out;
}

}  // namespace

TEST_CASE("scatter: Weibull and truncated normal factors of mean 1 and the asked spread", "[scatter]") {
  const std::size_t n = 300000;
  for (double m : {4.0, 10.0, 30.0}) {
    BondScatter s;
    s.weibull_modulus = m;
    const Moments mo = moments(s, n);
    const double g1 = std::tgamma(1 + 1 / m), g2 = std::tgamma(1 + 2 / m);
    INFO("Weibull modulus " << m);
    CHECK(mo.mean == Approx(1.0).margin(0.003));
    CHECK(mo.sd == Approx(std::sqrt(g2 / (g1 * g1) - 1)).epsilon(0.01));
    CHECK(mo.min > 0);
    CHECK(std::abs(mo.lag1) < 0.01);  // neighbouring slots are independent draws
  }
  BondScatter s;
  s.kind = BondScatter::Kind::Normal;
  s.cov = 0.1;
  Moments mo = moments(s, n);
  CHECK(mo.mean == Approx(1.0).margin(0.001));
  CHECK(mo.sd == Approx(0.1).epsilon(0.01));
  CHECK(std::abs(mo.lag1) < 0.01);
  // Wide enough that a sixth of the draws would be negative: truncated, all positive.
  s.cov = 1.0;
  mo = moments(s, n);
  CHECK(mo.min > 0);
  CHECK(mo.mean > 1.1);  // the truncated normal's mean, 1 + phi(1)/Phi(1) = 1.288
  CHECK(mo.mean == Approx(1.288).margin(0.01));
}

TEST_CASE("scatter: a factor depends only on the seed and the slot", "[scatter]") {
  BondScatter a, b;
  b.seed = 2;
  CHECK(scatter_factor(a, 1, 12345) == scatter_factor(a, 1, 12345));
  CHECK(scatter_factor(a, 1, 12345) != scatter_factor(b, 1, 12345));
  CHECK(scatter_factor(a, 0, 12345) != scatter_factor(a, 1, 12345));
  CHECK(scatter_factor(a, 2, 12345) != scatter_factor(a, 2, 12346));
  // A thread's first slot draws what it draws in a serial sweep: nothing sequential to carry.
  std::vector<double> forward, backward;
  for (std::uint64_t k = 0; k < 100; ++k) forward.push_back(scatter_factor(a, 0, k));
  for (std::uint64_t k = 100; k-- > 0;) backward.push_back(scatter_factor(a, 0, k));
  std::reverse(backward.begin(), backward.end());
  CHECK(forward == backward);
}

TEST_CASE("scatter: each bond of a scattered material breaks at its own length", "[scatter]") {
  const Scene plain = parse_scene(read_file(source_dir() + "/tests/data/tiny_plate.toml"), "plain.toml");
  const Assembly pa = assemble(plain);
  for (const AxialBonds* b : bond_effects(*pa.simulation)) CHECK_FALSE(b->scattered());  // no per-bond array

  const Scene scat = parse_scene(with_disorder("tiny_plate.toml", "distribution = \"weibull\"\nmodulus = 8\nseed = 5\n"),
                                 "scattered.toml");
  const Assembly sa = assemble(scat);
  const auto bonds = bond_effects(*sa.simulation);
  REQUIRE(bonds.size() == 1);
  REQUIRE(bonds[0]->scattered());
  const BondLaw& law = bonds[0]->law();
  const double r0 = law.rest_length(), strain = law.failure_strain();
  const auto& lat = sa.simulation->body().lattice;
  std::vector<double> f;
  for (int d = 0; d < kDirections; ++d)
    for (std::size_t k = 0; k < lat.size(); ++k)
      if (bonds[0]->intact(d, k)) f.push_back((bonds[0]->break_length(d, k) / r0 - 1) / strain);
  REQUIRE(f.size() == sa.simulation->body().bond_count);
  double mean = 0;
  for (double x : f) mean += x;
  mean /= static_cast<double>(f.size());
  CHECK(mean == Approx(1.0).margin(0.02));  // ~1,000 bonds, CoV 0.15: sd of the mean 0.005
  CHECK(*std::min_element(f.begin(), f.end()) < 0.8);
  CHECK(*std::max_element(f.begin(), f.end()) > 1.15);
  // The same seed in another scene file: the same lengths, bond by bond.
  const Assembly again = assemble(scat);
  for (int d = 0; d < kDirections; ++d)
    for (std::size_t k = 0; k < lat.size(); k += 7)
      CHECK(bond_effects(*again.simulation)[0]->break_length(d, k) == bonds[0]->break_length(d, k));
}

TEST_CASE("scatter: the [material.disorder] keys are checked", "[scatter][scene]") {
  auto error_of = [](const std::string& table) {
    try {
      parse_scene(with_disorder("tiny_plate.toml", table), "d.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  CHECK(error_of("distribution = \"uniform\"\n").find("material[0].disorder.distribution") != std::string::npos);
  CHECK(error_of("distribution = \"weibull\"\n").find("disorder.modulus: (missing)") != std::string::npos);
  CHECK(error_of("distribution = \"weibull\"\nmodulus = 0.5\n").find("allowed range [1, 1000]") != std::string::npos);
  CHECK(error_of("distribution = \"weibull\"\nmodulus = 5\ncov = 0.1\n").find("disorder.cov: 0.1: unknown key") !=
        std::string::npos);
  CHECK(error_of("distribution = \"normal\"\ncov = 1.5\n").find("allowed range (0, 1]") != std::string::npos);
  CHECK(error_of("distribution = \"normal\"\ncov = 0.1\nseed = 1.5\n").find("a whole number") != std::string::npos);
  CHECK(error_of("distribution = \"normal\"\ncov = 0.1\nseed = 4\n") == "(loaded)");
}

TEST_CASE("scatter: 1 and 2 threads break the same bonds", "[scatter][determinism]") {
  // The wide plate is above the size from which the rows are split between threads; pulled
  // at 3,000 cm/s it breaks over a hundred bonds within 0.06 ms.
  TempDir tmp("scatter-threads");
  std::string text = with_disorder("wide_plate.toml", "distribution = \"normal\"\ncov = 0.1\nseed = 7\n");
  auto replace = [&text](const std::string& from, const std::string& to) {
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
  };
  replace("end_ms = 2.0", "end_ms = 0.06");
  replace("[0.0, 80.0]", "[0.0, 3000.0]");
  replace("[0.0, -80.0]", "[0.0, -3000.0]");
  write_file(tmp.path / "wide.toml", text);
  const auto one = tmp.path / "one", two = tmp.path / "two";
  const std::string run = hlpm_binary() + " run " + (tmp.path / "wide.toml").string() +
                          " --quiet --snapshots-every 0 --checkpoint-every 0 --out ";
  REQUIRE(run_shell(run + one.string() + " --threads 1") == 0);
  REQUIRE(run_shell(run + two.string() + " --threads 2") == 0);
  CHECK(read_file(one / "crack_tip.csv") == read_file(two / "crack_tip.csv"));
  CHECK(read_file(one / "energy.csv") == read_file(two / "energy.csv"));
  const std::string summary = read_file(one / "summary.json");
  const auto at = summary.find("\"broken_bonds\": ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stoi(summary.substr(at + 16)) > 50);
}
