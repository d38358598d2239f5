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

  void transfer(Transfer& t) {
    t("main_crack", main_crack);
    t("tip_x", tip_x);
    t("tip_y", tip_y);
    t("length_projected", length_projected);
    t("length_path", length_path);
    t("roughness", roughness);
    t("microcracks_ahead", microcracks_ahead);
    t("clusters", clusters);
    t("broken_bonds", broken_bonds);
  }
};

// One crack of the run (cracks.csv): a cluster of broken bonds, in the reference configuration.
struct CrackRecord {
  bool main = false;         // the main crack
  bool notch = false;        // it holds the notch
  double start_time = 0;     // s, when its oldest bond broke (0 for the notch)
  double start_x = 0, start_y = 0;  // cm, that bond's midpoint (for the notch, its first cut bond)
  double tip_x = 0, tip_y = 0;      // cm, its bond midpoint farthest along the crack direction
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // cm, the box around its bond midpoints
  double length = 0;         // cm, the largest distance between two of its bond midpoints
  double mouth_distance = 0; // cm, from the mouth to its nearest bond midpoint
  std::size_t broken_bonds = 0;      // broken bonds in it (notch bonds never count)
  std::vector<int> materials;        // the materials it broke bonds inside, ascending
  std::size_t interface_bonds = 0;   // its broken bonds between two materials
};

// Clusters broken bonds and follows the main crack: the cluster that holds the notch, or,
// without a notch, the cluster with the broken bond nearest the mouth, once one lies within
// the body's depth along the direction from the mouth (far_edge): on a beam the crack under
// the load, not a crack at a support that broke first. Until then there is no main crack. Two broken bonds are joined when they share a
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
  // Every crack so far, in the order they started (oldest bond first).
  std::vector<CrackRecord> cracks() const;
  // Broken bonds in the main crack (its notch bonds excluded).
  std::size_t main_crack_bonds() const { return main_node_ < 0 ? 0 : bonds_[static_cast<std::size_t>(sets_.find(main_node_))]; }
  // Distance from the mouth to the far edge of the body along the direction, cm.
  double far_edge() const { return far_edge_; }

  void save(Archive& a) const { save_fields(*this, a); }
  void restore(const Archive& a) { restore_fields(*this, a); }
  // The fields save and restore carry, under "tracker/".
  void transfer(Transfer& t);

 private:
  struct Point {
    double along, across;
  };
  void unite(int a, int b);
  Point midpoint(std::uint32_t slot) const;
  void attach(std::uint32_t slot, bool counts, double time);
  void join_loose_chains(std::size_t p);
  double mouth_distance(int node) const;  // cm, of the node's bond midpoint

  TriangularLattice lattice_;
  double mouth_x_, mouth_y_, dir_x_, dir_y_;
  double far_edge_ = 0;
  std::vector<std::int32_t> particle_node_;  // a node of a broken bond at each particle, -1 none
  std::vector<Point> points_;                // per node
  std::vector<double> times_;                // per node, s, when its bond broke (notch: 0)
  std::vector<std::int32_t> end_materials_;  // per node, the materials of its bond's two ends
  std::vector<std::int16_t> material_;       // per grid point, the body's
  DisjointSets sets_;                        // the clusters, over nodes
  std::vector<std::size_t> bonds_;           // counted bonds per cluster, valid at its root
  CrackJoin join_ = CrackJoin::LooseChain;
  LooseChainRule loose_chain_;
  // Per grid point, bit m for neighbour direction m (see lattice_neighbour): an original bond
  // there (fixed), and a bond there broken or cut by a notch (grows).
  std::vector<std::uint8_t> bonded_;
  std::vector<std::uint8_t> lost_;
  // The node that decides the main crack: a notch bond (fixed), or the broken bond nearest
  // the mouth within far_edge_ of it.
  std::int32_t main_node_ = -1;
  bool notched_ = false;
  std::size_t broken_ = 0;
};

}  // namespace hlpm
