#pragma once
// Scatter of bond strength (docs/model.md 3.6): each bond's failure strain is the law's times a
// factor of mean 1, drawn from a Weibull or a truncated normal distribution. Each factor is a
// pure function of (seed, bond slot), a counter-based hash with no sequential generator state,
// so the draw is the same for any thread count, any row split and after a resume (a checkpoint
// keeps only the seed's scene: the factors are drawn again, bit for bit).
#include <cstdint>

namespace hlpm {

struct BondScatter {
  enum class Kind { Weibull, Normal };
  Kind kind = Kind::Weibull;
  double weibull_modulus = 10;  // m: CoV ~ 1.2/m for large m
  double cov = 0.1;             // the normal's coefficient of variation (before truncation)
  std::uint64_t seed = 1;
};

// The factor of the bond in slot (direction d, owner grid index k): > 0, of mean 1 (the normal
// truncated to positive values has a mean a little above 1 when cov is large).
double scatter_factor(const BondScatter& s, int d, std::uint64_t k);

// A uniform double in (0, 1) from (seed, counter): splitmix64 of the pair.
double hash_uniform(std::uint64_t seed, std::uint64_t counter);

}  // namespace hlpm
