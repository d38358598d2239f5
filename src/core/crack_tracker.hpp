#pragma once
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/body.hpp"
#include "core/crack_join.hpp"
#include "core/disjoint_sets.hpp"
#include "core/effect.hpp"

namespace hlpm {

// One reading of the main crack (docs/model.md 5). Geometry is in the reference (undeformed)
// configuration, so lengths are material lengths and do not grow with the body's stretch.
struct CrackReading {
  bool main_crack = false;       // a main crack exists (the notch, or a first broken bond)
  double tip_x = 0, tip_y = 0;   // cm
  double length_projected = 0;   // tip's distance from the mouth along the direction, cm
  double length_path = 0;        // along the crack's path from the mouth, cm
  double roughness = 0;          // RMS distance of the path from its least-squares line, cm
  int microcracks_ahead = 0;     // other clusters reaching beyond the tip
  int clusters = 0;              // all clusters of broken bonds, the main crack included
  std::size_t broken_bonds = 0;  // every bond broken so far (notch bonds never count)
};

// Clusters broken bonds and follows the main crack: the cluster that holds the notch, or,
// without a notch, the first bond that broke. Two broken bonds are joined when they share a
// particle (any two bonds of a lattice triangle do); with CrackJoin::LooseChain also across an
// intact bond that is a loose chain (see LooseChainRule): a crack that steps from one row gap
// to the next past such a bond stays one crack, while a microcrack that the main crack has not
// reached stays apart. CrackJoin::Neighbours joins across any intact bond between two damaged
// particles.
class CrackTracker {
 public:
  // direction: the direction the crack is expected to grow along; mouth: where it starts.
  CrackTracker(const Body& body, double mouth_x, double mouth_y, double direction_x, double direction_y,
               CrackJoin join = CrackJoin::LooseChain);

  void add(const BreakEvent& e);
  CrackReading read() const;
  // Broken bonds in the main crack (its notch bonds excluded).
  std::size_t main_crack_bonds() const { return main_node_ < 0 ? 0 : bonds_[static_cast<std::size_t>(sets_.find(main_node_))]; }
  // Distance from the mouth to the far edge of the body along the direction, cm.
  double far_edge() const { return far_edge_; }

  void save(Archive& a) const;
  void restore(const Archive& a);

 private:
  struct Point {
    double along, across;
  };
  void unite(int a, int b);
  Point midpoint(std::uint32_t slot) const;
  void attach(std::uint32_t slot, bool counts);
  void join_loose_chains(std::size_t p);

  TriangularLattice lattice_;
  double mouth_x_, mouth_y_, dir_x_, dir_y_;
  double far_edge_ = 0;
  std::vector<std::int32_t> particle_node_;  // a node of a broken bond at each particle, -1 none
  std::vector<Point> points_;                // per node
  DisjointSets sets_;                        // the clusters, over nodes
  std::vector<std::size_t> bonds_;           // counted bonds per cluster, valid at its root
  CrackJoin join_ = CrackJoin::LooseChain;
  LooseChainRule loose_chain_;
  // Per grid point, bit m for neighbour direction m (see lattice_neighbour): an original bond
  // there (fixed), and a bond there broken or cut by a notch (grows).
  std::vector<std::uint8_t> bonded_;
  std::vector<std::uint8_t> lost_;
  std::int32_t main_node_ = -1;
  std::size_t broken_ = 0;
};

}  // namespace hlpm
