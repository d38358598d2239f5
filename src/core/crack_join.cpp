#include "core/crack_join.hpp"

#include <cmath>
#include <numbers>

namespace hlpm {

std::array<int, 2> lattice_neighbour(int m, int i, int j) {
  const int odd = j & 1;  // odd rows are shifted by +r0/2
  switch (m) {
    case 0: return {i + 1, j};
    case 1: return {i + odd, j + 1};
    case 2: return {i - 1 + odd, j + 1};
    case 3: return {i - 1, j};
    case 4: return {i - 1 + odd, j - 1};
    default: return {i + odd, j - 1};
  }
}

LooseChainRule::LooseChainRule(double direction_x, double direction_y) {
  const double norm = std::hypot(direction_x, direction_y);
  const double nx = -direction_y / norm, ny = direction_x / norm;
  // The lattice's directions are 60 degrees apart, so at most one pair lies within 15 degrees
  // of the crack direction; a crack direction between two lattice directions leaves none along it.
  const double along = std::sin(15.0 * std::numbers::pi / 180.0);
  for (int m = 0; m < kNeighbourDirections; ++m) {
    const double a = m * std::numbers::pi / 3.0;
    const double s = std::cos(a) * nx + std::sin(a) * ny;
    side_[static_cast<std::size_t>(m)] = s > along ? 1 : s < -along ? -1 : 0;
    if (s > along) above_ = static_cast<std::uint8_t>(above_ | (1u << m));
    if (s < -along) below_ = static_cast<std::uint8_t>(below_ | (1u << m));
  }
}

bool LooseChainRule::loose(std::uint8_t lost_p, std::uint8_t lost_q, int m) const {
  const bool p_above = (lost_p & above_) != 0, p_below = (lost_p & below_) != 0;
  const bool q_above = (lost_q & above_) != 0, q_below = (lost_q & below_) != 0;
  const int side = side_[static_cast<std::size_t>(m)];
  if (side > 0) return q_above && p_below;  // q is the upper end
  if (side < 0) return p_above && q_below;  // p is the upper end
  return (p_above && q_below) || (p_below && q_above);
}

}  // namespace hlpm
