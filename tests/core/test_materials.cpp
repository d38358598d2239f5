// Calibration of the LJ law against the paper's Table 2 (docs/model.md 3.1), and the law's own consistency.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/materials.hpp"
#include "core/units.hpp"

using namespace hlpm;

namespace {
struct Row {
  double p, q, G, H, E_GPa, necking, sigma_paper_MPa;
};
// The paper's Table 2, r0 = 0.2 cm, as restated in docs/model.md 3.1.
const Row kTable[] = {{3, 5, 2.473e7, 9.892e5, 15.457, 1.29, 86.205},
                      {5, 10, 1.781e6, 5.698e2, 69.557, 1.15, 263.570},
                      {7, 14, 1.102e5, 1.411, 150.706, 1.11, 441.534}};

// Agreement to 4 significant digits: the table's value is the computed one rounded.
bool four_digits(double computed, double table) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(table))) - 3);
  return std::abs(computed - table) <= 0.5 * unit * (1 + 1e-9);
}
}  // namespace

TEST_CASE("calibration from E reproduces the paper's G, H and E to 4 digits", "[materials]") {
  for (const Row& row : kTable) {
    const auto lj = lennard_jones_from_modulus(row.p, row.q, 0.2, row.E_GPa * units::dyn_per_cm2_per_GPa);
    INFO("(p,q) = (" << row.p << "," << row.q << ")  G = " << lj.G << "  H = " << lj.H);
    CHECK(four_digits(lj.G, row.G));
    CHECK(four_digits(lj.H, row.H));
    CHECK(lj.youngs_modulus() / units::dyn_per_cm2_per_GPa == Approx(row.E_GPa).epsilon(1e-12));
    // From the paper's own G, rounded to 4 digits, E comes back within that rounding.
    const auto from_g = lennard_jones_from_G(row.p, row.q, 0.2, row.G);
    CHECK(from_g.youngs_modulus() / units::dyn_per_cm2_per_GPa == Approx(row.E_GPa).epsilon(5e-4));
  }
}

TEST_CASE("necking length is where dF/dr vanishes, matching the table to its two decimals", "[materials]") {
  for (const Row& row : kTable) {
    const auto lj = lennard_jones_from_modulus(row.p, row.q, 0.2, row.E_GPa * units::dyn_per_cm2_per_GPa);
    const double rd = lj.necking_length();
    CHECK(rd / 0.2 == Approx(std::pow(row.q / row.p, 1.0 / (row.q - row.p))).epsilon(1e-14));
    CHECK(std::abs(lj.stiffness(rd)) < 1e-9 * std::abs(lj.stiffness(0.2)));
    // The table prints 1.11 for (7,14), whose exact value 2^(1/7) = 1.1041; 0.01 covers its rounding.
    CHECK(std::abs(rd / 0.2 - row.necking) < 0.01);
  }
}

TEST_CASE("tensile strength: the consistent value and the paper's convention", "[materials]") {
  const double consistent_MPa[] = {1437, 3479, 5381};  // docs/model.md 3.1: "about"
  for (std::size_t i = 0; i < 3; ++i) {
    const Row& row = kTable[i];
    const auto lj = lennard_jones_from_modulus(row.p, row.q, 0.2, row.E_GPa * units::dyn_per_cm2_per_GPa);
    CHECK(lj.tensile_strength_paper_MPa() == Approx(row.sigma_paper_MPa).epsilon(2e-5));
    CHECK(lj.tensile_strength() / units::dyn_per_cm2_per_MPa == Approx(consistent_MPa[i]).epsilon(1e-3));
  }
}

TEST_CASE("the potential integrates the force (F = -dphi/dr) and has its minimum at r0", "[materials]") {
  for (const Row& row : kTable) {
    const auto lj = lennard_jones_from_modulus(row.p, row.q, 0.2, row.E_GPa * units::dyn_per_cm2_per_GPa);
    CHECK(std::abs(lj.force(0.2)) < 1e-9 * lj.G / std::pow(0.2, row.p));
    for (double r : {0.17, 0.2, 0.21, 0.23, 0.25}) {
      const double h = 1e-6 * r;
      const double dphi = (lj.potential(r + h) - lj.potential(r - h)) / (2 * h);
      CHECK(-dphi == Approx(lj.force(r)).epsilon(1e-6).margin(1e-6 * lj.G / std::pow(0.2, row.p)));
    }
  }
  // p = 1 takes the logarithmic branch.
  const auto lj1 = lennard_jones_from_modulus(1, 2, 0.2, 1e11);
  const double r = 0.22, h = 1e-7;
  CHECK(-(lj1.potential(r + h) - lj1.potential(r - h)) / (2 * h) == Approx(lj1.force(r)).epsilon(1e-6));
}

TEST_CASE("linear elastic-brittle law from E and strengths (Eq. 15, 23)", "[materials]") {
  const double E = 3.0 * units::dyn_per_cm2_per_GPa, st = 60 * units::dyn_per_cm2_per_MPa;
  const auto lb = linear_brittle_from_modulus(0.05, E, st, 0.0);
  CHECK(lb.S0 == Approx(E * 0.05));
  CHECK(lb.rt == Approx(0.05 * (1 + 0.02)));
  CHECK(lb.rc == 0.0);
  const auto lc = linear_brittle_from_modulus(0.05, E, st, 300 * units::dyn_per_cm2_per_MPa);
  CHECK(lc.rc == Approx(0.05 * (1 - 0.1)));
}
