#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "core/lattice.hpp"
#include "core/leapfrog.hpp"
#include "core/state.hpp"

namespace hlpm {

class RowPass;

// A bond that broke during a force evaluation (docs/model.md 3.1: permanently, once r > rd).
struct BreakEvent {
  std::uint32_t slot = 0;  // direction * grid size + owning particle
  double time = 0;         // s
  double energy = 0;       // phi(r) - phi(r0) the bond held when it broke, erg
  // The part of that energy another effect goes on storing: contact takes a pair that broke
  // closer than r0 over and holds its overlap (docs/model.md 5, energy bookkeeping), erg.
  double kept = 0;
  bool compressive = false;  // it broke shorter than its rest length (crushed)
};

// The kick and drift of a step, for the bonds' row pass that advances the state itself (RowPass):
// the simulation's leapfrog, written to the next arrays.
struct Advance {
  KickDrift leapfrog;
  double *x_next = nullptr, *y_next = nullptr, *vx_next = nullptr, *vy_next = nullptr;
  std::int64_t runaway = 0;  // particles past the leapfrog's vmax or not finite
};

struct ForceContext {
  State& state;
  std::vector<BreakEvent>& breaks;  // effects append the bonds they broke
  double dt = 0;                    // s, the step that follows this evaluation
  // Energy dissipated in reaching these positions (the damage of softening bonds), erg: booked
  // with this step's reading, as a break's released energy is.
  double dissipated = 0;
  // Work of the effects' external loads on the body (dead loads) since their last evaluation,
  // erg: booked with this step's reading as the prescribed motions' work is.
  double external_work = 0;
};

// When an effect's forces are evaluated within a step. Effects whose forces depend on the
// positions alone and on no break (fixed rigid tools) come first, so that the bonds' single
// pass (RowPass) can add onto them and advance each row at once; then the bonds; then the
// effects that read the break events of the same evaluation (angular springs die with their
// bonds, contact acts between particles that just lost one); damping, which reads only
// velocities, comes last. Effects of one phase keep the order they were assembled in.
enum class EffectPhase : std::uint8_t { Positions = 0, Bonds = 1, AfterBreaks = 2, Velocities = 3 };

// One physical effect (axial bonds of one law, damping, ...). A simulation holds only the
// effects its scene needs; an absent effect allocates nothing and is never called.
class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;
  virtual EffectPhase phase() const = 0;
  // Adds this effect's forces at the current positions (and half-step velocities) to fx, fy.
  virtual void add_forces(ForceContext& ctx) = 0;
  // Stored energy at the current positions, erg (0 for effects that store none).
  virtual double potential_energy(const State&) const { return 0.0; }
  // Energy dissipated over the last step of length dt, erg (damping).
  virtual double dissipated_last_step() const { return 0.0; }
  // An upper bound on omega^2 of the fastest mode this effect adds, 1/s^2 (docs/model.md 2).
  virtual double max_frequency_squared() const { return 0.0; }
  // True when the last evaluation found an intact bond shorter than the compression range
  // the stable step was computed for (docs/model.md 2).
  virtual bool over_compressed() const { return false; }
  // Widens the compression range (1 - r/r0) the stiffness bound above is taken over.
  virtual void set_compression_allowance(double) {}
  // The shortest intact bond now, as a fraction of its rest length (1: no bonds). A scan:
  // for samples and failure reports, not every step.
  virtual double min_length_ratio(const State&) const { return 1.0; }
  // The same, as found by the last potential_energy() (a sample), without another scan.
  virtual double sampled_min_length_ratio() const { return 1.0; }
  // What this effect carries from one step to the next (broken bonds, neighbour lists, the
  // compression allowance), saved and restored by the same list (Transfer). An effect whose
  // forces depend only on the state has none.
  virtual void transfer(Transfer&) {}
  // True while this effect adds no force unless a bond breaks in the evaluation (contact on an
  // intact lattice): the bonds may then step alone, the step redone as usual if one breaks.
  virtual bool idle_without_breaks() const { return false; }
  // Its row pass when, as one of a simulation's bond groups, it can compute every particle's
  // force a row at a time and let each row be advanced as soon as its force is final: one pass
  // over memory instead of four (docs/model.md 2, RowPass); nullptr when it cannot. The bits
  // are those of add_forces and the leapfrog.
  virtual RowPass* row_pass() { return nullptr; }
  // The force this effect's fixed external tools (one-sided supports) exerted on the body at
  // the last evaluation, added to reaction, dyn; effects without such tools add nothing.
  virtual void add_support_reaction(std::array<double, 2>& /*reaction*/) const {}
  // An effect with a body of its own (a rigid striker, docs/model.md 4.1) steps it with the
  // particles' leapfrog: its kinetic energy at the integer time by the particles' rule
  // (1/2 M v(k-1/2) . v(k+1/2), v(0) itself at the first step), erg, and its kick and drift
  // after theirs (true when it runs away). Effects without one add nothing.
  virtual bool has_own_body() const { return false; }
  virtual double own_kinetic_energy(const KickDrift& /*step*/, bool /*first_step*/) const { return 0.0; }
  virtual bool advance_own(const KickDrift& /*step*/, bool /*first_step*/) { return false; }
  // Appends the two particle indices of each intact bond this effect holds (for drawing them).
  virtual void append_intact_bonds(std::vector<std::uint32_t>& /*ends*/) const {}
  // This effect's bonds at particle k, for a failure report ("" when it has none there).
  virtual std::string describe_particle(const State&, std::size_t /*k*/) const { return {}; }
};

// The particle set an effect alone acts on, for the stable step's bound (stable_step.hpp): a
// material's index for its own bonds and springs, kSpansParticleSets for an effect that acts
// across materials (interface bonds, contact, rigid tools, damping).
inline constexpr int kSpansParticleSets = -1;

// An effect as a builder hands it to a simulation: with the particle set it acts on.
struct PlacedEffect {
  std::unique_ptr<Effect> effect;
  int particle_set = kSpansParticleSets;
};

}  // namespace hlpm
