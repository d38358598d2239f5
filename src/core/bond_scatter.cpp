#include "core/bond_scatter.hpp"

#include <cmath>
#include <numbers>

namespace hlpm {

namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr double kPi = std::numbers::pi;

}  // namespace

double hash_uniform(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ counter);
  // The top 53 bits, shifted by half a unit: never 0, never 1.
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

double scatter_factor(const BondScatter& s, int d, std::uint64_t k) {
  // Each slot owns a block of counters: the first for the Weibull draw, pairs for the normal's
  // Box-Muller attempts.
  const std::uint64_t slot = k * 3 + static_cast<std::uint64_t>(d);
  const std::uint64_t base = slot << 8;
  if (s.kind == BondScatter::Kind::Weibull) {
    // Scale 1/Gamma(1 + 1/m): mean 1.
    const double u = hash_uniform(s.seed, base);
    return std::pow(-std::log(u), 1.0 / s.weibull_modulus) / std::tgamma(1.0 + 1.0 / s.weibull_modulus);
  }
  // Rejection of non-positive draws: a fixed sequence of attempts per slot, so still a pure
  // function of (seed, slot). With cov <= 1 an attempt is rejected with probability <= 0.16.
  for (std::uint64_t attempt = 0; attempt < 127; ++attempt) {
    const double u1 = hash_uniform(s.seed, base + 2 * attempt + 1);
    const double u2 = hash_uniform(s.seed, base + 2 * attempt + 2);
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    const double f = 1.0 + s.cov * z;
    if (f > 0) return f;
  }
  return 1.0;  // 127 rejections in a row: probability below 1e-100
}

}  // namespace hlpm
