#pragma once
#include <array>
#include <cstdint>
#include "core/option_names.hpp"

namespace hlpm {

// When two broken bonds belong to one crack (docs/model.md 5; the scene key crack.join).
enum class CrackJoin : std::uint8_t {
  SharedParticle,  // "shared_particle": they share a particle
  Neighbours,      // "neighbours": also when a particle of one is a nearest neighbour of one of the other
  LooseChain,      // "loose_chain" (default): also across an intact bond that is a loose chain (below)
};
inline constexpr OptionName<CrackJoin> kCrackJoinNames[] = {{"shared_particle", CrackJoin::SharedParticle},
                                                            {"neighbours", CrackJoin::Neighbours},
                                                            {"loose_chain", CrackJoin::LooseChain}};
inline const char* crack_join_name(CrackJoin join) { return option_name(kCrackJoinNames, join); }

// The six nearest neighbours of a particle, m = 0..5 counter-clockwise from East, 60 degrees
// apart: E, NE, NW, W, SW, SE. Directions m and m + 3 are the same bond seen from its two ends.
inline constexpr int kNeighbourDirections = 6;
// Grid position (i', j') of neighbour m of particle (i, j); it may lie outside the grid.
std::array<int, 2> lattice_neighbour(int m, int i, int j);

// The loose-chain rule. A fast crack does not stay in one row gap: it steps to the next gap
// and leaves behind an intact bond that still links the two faces. Such a bond is a loose
// chain when the crack passes above its upper end and below its lower end ("above": along
// the normal n of the crack direction, the side the load pulls to): the upper end is then on
// the lower face of one crack segment and the lower end on the upper face of the other. As
// the crack opens along n the faces move apart, so the bond is compressed (a diagonal bond)
// or only turned, stretched to second order (a bond along the crack direction): either way it
// holds nothing across the crack, and the two segments are one crack. A bond whose two ends
// both lost bonds on the same side is a ligament the crack has not yet cut (e.g. the last
// intact diagonal before a microcrack on the same row gap): it is stretched by the opening
// and carries the load, so the microcrack stays apart until that ligament breaks.
// A bond within 15 degrees of the crack direction has no upper end; either assignment joins.
// Bonds at 60 degrees to the crack direction carry the load at first order (sin 60 of it).
class LooseChainRule {
 public:
  // The crack direction (any length); its normal n is the direction turned by +90 degrees.
  LooseChainRule(double direction_x, double direction_y);
  // lost_p, lost_q: bit m set where that particle's bond in direction m is broken or was cut
  // by a notch. The intact bond leaves p in direction m and reaches q.
  bool loose(std::uint8_t lost_p, std::uint8_t lost_q, int m) const;

 private:
  std::array<int, kNeighbourDirections> side_{};  // +1 above, -1 below, 0 along the crack
  std::uint8_t above_ = 0, below_ = 0;            // masks of the directions with side +1, -1
};

}  // namespace hlpm
