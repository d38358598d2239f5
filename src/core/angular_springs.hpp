#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body.hpp"
#include "core/effect.hpp"

namespace hlpm {

// Eq. 17: S_phi = sqrt(3) (1 - 3 nu) E r0^2 / (18 (1 - nu^2)), dyn; 0 at nu = 1/3.
double angular_spring_stiffness(double youngs_modulus_dyn_cm2, double poisson_ratio, double r0);

// Angular springs of one material (docs/model.md 3.3, Eqs. 16-17). Choice: each pair of adjacent bonds
// at a particle stores U = 1/2 S_phi r0 (phi - phi0)^2 with phi0 = 60 deg, and the forces are
// its exact gradient. The angles are those of the lattice triangles: every triangle whose three
// particles are of this material and whose three bonds exist holds three springs, one at each
// corner. A spring dies, permanently, with either of its two bonds.
//
// Layout: every particle owns an up triangle (itself, its East and its NorthEast partner) and
// a down triangle (itself, its NorthEast and its NorthWest partner), so a row of triangles
// streams through memory like a row of bonds. Each triangle's corner forces go to a slot; a
// gather then sums every particle's six contributions in one fixed order.
class AngularSprings final : public Effect {
 public:
  // material: the index in body.materials; stiffness: S_phi, dyn.
  AngularSprings(std::string name, const Body& body, int material, double stiffness, double min_mass,
                 double max_compression);

  std::string name() const override { return name_; }
  // A spring dies with either of its bonds in the evaluation that breaks it.
  EffectPhase phase() const override { return EffectPhase::AfterBreaks; }
  // Must run after the axial bonds of the same step: it reads their break events.
  void add_forces(ForceContext& ctx) override;
  double potential_energy(const State& s) const override;
  // Energy held by springs that died in the last evaluation; it leaves the system as the
  // energy of a broken bond does, and is booked as dissipated so the balance still closes.
  double dissipated_last_step() const override { return released_last_; }
  double max_frequency_squared() const override;
  void set_compression_allowance(double c) override { max_compression_ = c; }
  void transfer(Transfer& t) override;

  std::size_t spring_count() const { return spring_count_; }
  std::size_t intact_count() const;
  double stiffness() const { return stiffness_; }

  // The corners of a triangle of kind t (0 up, 1 down) owned by grid point k, counter-clockwise.
  std::array<std::size_t, 3> corners(int t, std::size_t k) const;

 private:
  void kill_springs_of(std::uint32_t slot, const State& s);

  std::string name_;
  TriangularLattice lattice_;
  double stiffness_;  // S_phi, dyn
  double min_mass_;
  double max_compression_;
  int row_begin_ = 0, row_end_ = 0;  // owner rows [begin, end)
  std::size_t spring_count_ = 0;
  // alive_[t][c][k]: 1 while corner c of triangle (t, k) holds a spring (a product, not a branch).
  std::array<std::array<std::vector<double>, 3>, 2> alive_;
  // f_[t][c][k]: force on corner c of triangle (t, k), dyn.
  std::array<std::array<std::vector<double>, 3>, 2> fx_, fy_;
  double released_last_ = 0;
};

}  // namespace hlpm
