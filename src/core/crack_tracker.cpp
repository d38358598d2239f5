#include "core/crack_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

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
  material_ = body.material;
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
      if (body.notch[d][k]) attach(lattice_.pack({static_cast<BondDirection>(d), k}), false, 0.0);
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

void CrackTracker::attach(std::uint32_t slot, bool counts, double time) {
  const int node = sets_.add();
  points_.push_back(midpoint(slot));
  bonds_.push_back(counts ? 1 : 0);
  times_.push_back(counts ? time : -1.0);
  const BondSlot bond = lattice_.unpack(slot);
  const auto [k, kp] = lattice_.bond_ends(bond);
  end_materials_.push_back(material_[k]);
  end_materials_.push_back(material_[kp]);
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
  if (!counts) {
    notched_ = true;
    if (main_node_ < 0) main_node_ = node;  // the notch is the main crack, for the whole run
    return;
  }
  ++broken_;
  if (notched_) return;
  // No notch: the crack nearest the mouth, once one is within the body's depth of it. A crack
  // that reaches nearer takes over, so a crack under the load outranks one that began earlier.
  const double distance = mouth_distance(node);
  if (distance <= far_edge_ && (main_node_ < 0 || distance < mouth_distance(main_node_))) main_node_ = node;
}

double CrackTracker::mouth_distance(int node) const {
  const Point& p = points_[static_cast<std::size_t>(node)];
  return std::hypot(p.along, p.across);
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

void CrackTracker::add(const BreakEvent& e) { attach(e.slot, true, e.time); }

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

namespace {

struct XY {
  double x, y;
};

double cross(const XY& o, const XY& a, const XY& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// The largest distance between two of the points: the farthest pair lies on their convex hull
// (monotone chain), which on a lattice holds few of a crack's midpoints.
double diameter(std::vector<XY> p) {
  if (p.size() < 2) return 0;
  std::sort(p.begin(), p.end(), [](const XY& a, const XY& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<XY> hull(2 * p.size());
  std::size_t h = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (h >= 2 && cross(hull[h - 2], hull[h - 1], p[i]) <= 0) --h;
    hull[h++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = h + 1; i-- > 0;) {
    while (h >= lower && cross(hull[h - 2], hull[h - 1], p[i]) <= 0) --h;
    hull[h++] = p[i];
  }
  double best = 0;
  for (std::size_t i = 0; i < h; ++i)
    for (std::size_t j = i + 1; j < h; ++j) best = std::max(best, std::hypot(hull[i].x - hull[j].x, hull[i].y - hull[j].y));
  return best;
}

}  // namespace

std::vector<CrackRecord> CrackTracker::cracks() const {
  const int main_root = main_node_ < 0 ? -1 : sets_.find(main_node_);
  std::map<int, std::size_t> index;  // root -> crack; roots are oldest nodes, so in start order
  for (std::size_t a = 0; a < points_.size(); ++a) index.try_emplace(sets_.find(static_cast<int>(a)), 0);
  std::vector<CrackRecord> out(index.size());
  std::vector<std::vector<XY>> points(index.size());
  std::vector<double> tip_along(index.size(), -1e300);
  std::size_t next = 0;
  for (auto& [root, i] : index) i = next++;
  const auto to_xy = [this](const Point& p) {
    return XY{mouth_x_ + p.along * dir_x_ - p.across * dir_y_, mouth_y_ + p.along * dir_y_ + p.across * dir_x_};
  };
  std::vector<std::set<int>> materials(index.size());
  for (std::size_t a = 0; a < points_.size(); ++a) {
    const int root = sets_.find(static_cast<int>(a));
    const std::size_t i = index.at(root);
    CrackRecord& c = out[i];
    const XY q = to_xy(points_[a]);
    if (static_cast<int>(a) == root) {
      c.main = root == main_root;
      c.start_time = std::max(0.0, times_[a]);
      c.start_x = q.x;
      c.start_y = q.y;
      c.x_min = c.x_max = q.x;
      c.y_min = c.y_max = q.y;
      c.mouth_distance = mouth_distance(root);
      c.broken_bonds = bonds_[a];
    }
    c.notch = c.notch || times_[a] < 0;
    c.x_min = std::min(c.x_min, q.x);
    c.x_max = std::max(c.x_max, q.x);
    c.y_min = std::min(c.y_min, q.y);
    c.y_max = std::max(c.y_max, q.y);
    c.mouth_distance = std::min(c.mouth_distance, mouth_distance(static_cast<int>(a)));
    if (points_[a].along > tip_along[i]) {
      tip_along[i] = points_[a].along;
      c.tip_x = q.x;
      c.tip_y = q.y;
    }
    const std::int32_t ma = end_materials_[2 * a], mb = end_materials_[2 * a + 1];
    if (ma == mb) materials[i].insert(ma);
    else if (times_[a] >= 0) ++c.interface_bonds;
    points[i].push_back(q);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].materials.assign(materials[i].begin(), materials[i].end());
    out[i].length = diameter(std::move(points[i]));
  }
  return out;
}

void CrackTracker::transfer(Transfer& t) {
  Transfer tracker = t.nested("tracker");
  tracker("particle_node", particle_node_);
  tracker.records("points", points_, &Point::along, &Point::across);
  tracker("times", times_, Length::Any);
  tracker("end_materials", end_materials_, Length::Any);
  tracker("notched", notched_);
  tracker("parent", sets_.parents(), Length::Any);
  tracker("bonds", bonds_, Length::Any);
  tracker("lost_directions", lost_);
  tracker("main_node", main_node_);
  tracker("broken", broken_);
}

}  // namespace hlpm
