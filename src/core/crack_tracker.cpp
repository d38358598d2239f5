#include "core/crack_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

namespace hlpm {

CrackTracker::CrackTracker(const Body& body, double mouth_x, double mouth_y, double direction_x, double direction_y,
                           CrackJoin join)
    : lattice_(body.lattice),
      mouth_x_(mouth_x),
      mouth_y_(mouth_y),
      join_(join),
      loose_chain_(direction_x, direction_y) {
  const double norm = std::hypot(direction_x, direction_y);
  dir_x_ = direction_x / norm;
  dir_y_ = direction_y / norm;
  particle_node_.assign(lattice_.size(), -1);
  lost_.assign(lattice_.size(), 0);
  bonded_.assign(lattice_.size(), 0);
  for (int d = 0; d < kDirections; ++d)
    for (int j = 0; j < lattice_.ny; ++j)
      for (int i = 0; i < lattice_.nx; ++i) {
        const std::size_t k = lattice_.index(i, j);
        if (!body.bond[static_cast<std::size_t>(d)][k]) continue;
        const auto [pi, pj] = lattice_.partner(static_cast<BondDirection>(d), i, j);
        bonded_[k] = static_cast<std::uint8_t>(bonded_[k] | (1u << d));
        bonded_[lattice_.index(pi, pj)] = static_cast<std::uint8_t>(bonded_[lattice_.index(pi, pj)] | (1u << (d + 3)));
      }
  for (int j = 0; j < lattice_.ny; ++j)
    for (int i = 0; i < lattice_.nx; ++i)
      if (body.present(lattice_.index(i, j)))
        far_edge_ = std::max(far_edge_, (lattice_.x(i, j) - mouth_x_) * dir_x_ + (lattice_.y(j) - mouth_y_) * dir_y_);
  // The notch is the seed of the main crack; its bonds never existed, so they never count.
  const std::size_t n = lattice_.size();
  for (int d = 0; d < kDirections; ++d)
    for (std::size_t k = 0; k < n; ++k)
      if (body.notch[d][k]) attach(lattice_.pack({static_cast<BondDirection>(d), k}), false);
}

CrackTracker::Point CrackTracker::midpoint(std::uint32_t slot) const {
  const BondSlot b = lattice_.unpack(slot);
  const int i = static_cast<int>(b.owner % static_cast<std::size_t>(lattice_.nx));
  const int j = static_cast<int>(b.owner / static_cast<std::size_t>(lattice_.nx));
  const auto [pi, pj] = lattice_.partner(b.direction, i, j);
  const double mx = 0.5 * (lattice_.x(i, j) + lattice_.x(pi, pj)) - mouth_x_;
  const double my = 0.5 * (lattice_.y(j) + lattice_.y(pj)) - mouth_y_;
  return {mx * dir_x_ + my * dir_y_, -mx * dir_y_ + my * dir_x_};
}

void CrackTracker::unite(int a, int b) {
  sets_.unite(a, b, [this](int root, int absorbed) {
    bonds_[static_cast<std::size_t>(root)] += bonds_[static_cast<std::size_t>(absorbed)];
  });
}

void CrackTracker::attach(std::uint32_t slot, bool counts) {
  const int node = sets_.add();
  points_.push_back(midpoint(slot));
  bonds_.push_back(counts ? 1 : 0);
  const BondSlot bond = lattice_.unpack(slot);
  const auto [k, kp] = lattice_.bond_ends(bond);
  const int d = bond.direction_index();
  lost_[k] = static_cast<std::uint8_t>(lost_[k] | (1u << d));
  lost_[kp] = static_cast<std::uint8_t>(lost_[kp] | (1u << (d + 3)));
  for (std::size_t p : {k, kp}) {
    if (particle_node_[p] >= 0) unite(node, particle_node_[p]);
    else particle_node_[p] = node;
  }
  // Only the bonds at the two particles whose losses grew can have become loose chains; the
  // rule is monotone in the losses, so the clusters do not depend on the order of the breaks.
  if (join_ == CrackJoin::LooseChain) {
    join_loose_chains(k);
    join_loose_chains(kp);
  }
  if (join_ == CrackJoin::Neighbours) {
    for (std::size_t p : {k, kp}) {
      const int i = static_cast<int>(p % static_cast<std::size_t>(lattice_.nx));
      const int row = static_cast<int>(p / static_cast<std::size_t>(lattice_.nx));
      const int odd = row & 1;
      const int neighbours[6][2] = {{i - 1, row},           {i + 1, row},           {i - 1 + odd, row + 1},
                                    {i + odd, row + 1},     {i - 1 + odd, row - 1}, {i + odd, row - 1}};
      for (const auto& q : neighbours) {
        if (q[0] < 0 || q[0] >= lattice_.nx || q[1] < 0 || q[1] >= lattice_.ny) continue;
        const std::int32_t other = particle_node_[lattice_.index(q[0], q[1])];
        if (other >= 0) unite(node, other);
      }
    }
  }
  if (counts) {
    ++broken_;
    if (main_node_ < 0) main_node_ = node;  // no notch: the first broken bond seeds the main crack
  } else if (main_node_ < 0) {
    main_node_ = node;
  }
}

void CrackTracker::join_loose_chains(std::size_t p) {
  const int i = static_cast<int>(p % static_cast<std::size_t>(lattice_.nx));
  const int j = static_cast<int>(p / static_cast<std::size_t>(lattice_.nx));
  for (int m = 0; m < kNeighbourDirections; ++m) {
    const unsigned bit = 1u << m;
    if (!(bonded_[p] & bit) || (lost_[p] & bit)) continue;  // no intact bond there
    const auto [qi, qj] = lattice_neighbour(m, i, j);
    const std::size_t q = lattice_.index(qi, qj);
    if (lost_[q] == 0 || !loose_chain_.loose(lost_[p], lost_[q], m)) continue;
    unite(particle_node_[p], particle_node_[q]);
  }
}

void CrackTracker::add(const BreakEvent& e) { attach(e.slot, true); }

CrackReading CrackTracker::read() const {
  CrackReading out;
  out.broken_bonds = broken_;
  if (main_node_ < 0) return out;
  out.main_crack = true;
  const int main_root = sets_.find(main_node_);
  // Bins half a spacing long along the direction give the path its points.
  const double bin = 0.5 * lattice_.spacing;
  std::map<long, std::pair<Point, int>> bins;
  std::map<int, double> reach;  // per other cluster: how far along it reaches
  double tip_along = -1e300;
  Point tip{0, 0};
  for (std::size_t a = 0; a < points_.size(); ++a) {
    const int root = sets_.find(static_cast<int>(a));
    const Point& p = points_[a];
    if (root == main_root) {
      if (p.along > tip_along) {
        tip_along = p.along;
        tip = p;
      }
      auto& b = bins[std::lround(std::floor(p.along / bin))];
      b.first.along += p.along;
      b.first.across += p.across;
      ++b.second;
    } else {
      auto [it, fresh] = reach.try_emplace(root, p.along);
      if (!fresh) it->second = std::max(it->second, p.along);
    }
  }
  out.clusters = 1 + static_cast<int>(reach.size());
  for (const auto& [root, along] : reach) out.microcracks_ahead += along > tip_along ? 1 : 0;
  out.tip_x = mouth_x_ + tip.along * dir_x_ - tip.across * dir_y_;
  out.tip_y = mouth_y_ + tip.along * dir_y_ + tip.across * dir_x_;
  out.length_projected = std::max(0.0, tip_along);

  std::vector<Point> path;
  path.reserve(bins.size());
  for (const auto& [key, b] : bins) path.push_back({b.first.along / b.second, b.first.across / b.second});
  double length = 0;
  Point prev{0, 0};  // the mouth
  for (const Point& p : path) {
    length += std::hypot(p.along - prev.along, p.across - prev.across);
    prev = p;
  }
  out.length_path = length;
  if (path.size() >= 3) {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(path.size()), 2);
    Eigen::VectorXd b(static_cast<Eigen::Index>(path.size()));
    for (std::size_t i = 0; i < path.size(); ++i) {
      A(static_cast<Eigen::Index>(i), 0) = 1.0;
      A(static_cast<Eigen::Index>(i), 1) = path[i].along;
      b(static_cast<Eigen::Index>(i)) = path[i].across;
    }
    const Eigen::VectorXd line = A.colPivHouseholderQr().solve(b);
    const Eigen::VectorXd residual = b - A * line;
    out.roughness = std::sqrt(residual.squaredNorm() / static_cast<double>(path.size()));
  }
  return out;
}

void CrackTracker::save(Archive& a) const {
  a.put("tracker/particle_node", particle_node_);
  std::vector<double> points;
  points.reserve(2 * points_.size());
  for (const Point& p : points_) {
    points.push_back(p.along);
    points.push_back(p.across);
  }
  a.put("tracker/points", points);
  a.put("tracker/parent", sets_.parents());
  std::vector<std::int64_t> bonds(bonds_.begin(), bonds_.end());
  a.put("tracker/bonds", bonds);
  a.put("tracker/lost_directions", lost_);
  a.put_int("tracker/main_node", main_node_);
  a.put_int("tracker/broken", static_cast<std::int64_t>(broken_));
}

void CrackTracker::restore(const Archive& a) {
  a.get("tracker/particle_node", particle_node_);
  std::vector<double> points;
  a.get("tracker/points", points, true);
  points_.resize(points.size() / 2);
  for (std::size_t i = 0; i < points_.size(); ++i) points_[i] = {points[2 * i], points[2 * i + 1]};
  a.get("tracker/parent", sets_.parents(), true);
  std::vector<std::int64_t> bonds;
  a.get("tracker/bonds", bonds, true);
  bonds_.assign(bonds.begin(), bonds.end());
  a.get("tracker/lost_directions", lost_);
  main_node_ = static_cast<std::int32_t>(a.get_int("tracker/main_node"));
  broken_ = static_cast<std::size_t>(a.get_int("tracker/broken"));
}

}  // namespace hlpm
