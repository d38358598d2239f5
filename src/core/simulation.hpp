#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "core/body.hpp"
#include "core/effect.hpp"
#include "core/prescribed_motion.hpp"
#include "core/state.hpp"

namespace hlpm {

// The run cannot go on: a non-finite state, or a bond compressed past the range the time
// step was computed for. The message names the step, the particle or bond and the likely cause.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Energy bookkeeping at an integer time (docs/model.md 5), erg.
struct EnergyReading {
  double time = 0;
  double kinetic = 0;
  double potential = 0;
  double external_work = 0;  // done by grips and loads since t = 0
  double released = 0;       // taken away by broken bonds
  double dissipated = 0;     // by damping, dying angular springs and softening bonds
  double initial = 0;        // kinetic + potential at t = 0
  // (kinetic + potential + released + dissipated - initial - work) / the larger of the
  // work and the initial energy.
  double balance_error() const;
  void transfer(Transfer& t) {
    t("time", time);
    t("kinetic", kinetic);
    t("potential", potential);
    t("external_work", external_work);
    t("released", released);
    t("dissipated", dissipated);
    t("initial", initial);
  }
};

struct SimulationOptions {
  double time_step = 0;        // s, the first step
  double max_compression = 0;  // the step is first computed for bonds down to (1 - this) r0
  // Past that compression: with adaptive, the allowance widens by at least 0.05 and the step
  // is recomputed as step_fraction of the stable limit, up to compression_limit; without it,
  // or past the limit, the run fails.
  bool adaptive = false;
  double step_fraction = 1.0;
  double compression_limit = 0.5;
  // A simulation whose bond groups all have a row pass (Effect::row_pass) steps them alone,
  // while its other effects are idle (Effect::idle_without_breaks); off, every
  // step takes the separate force, kick and drift passes. Both give the same bits (tested).
  bool step_alone = true;
};

// A body, the effects acting on it, and the leapfrog that advances them (docs/model.md 2):
//   v(1/2) = v(0) + dt/2 a(0);  v(k+1/2) = v(k-1/2) + dt a(k);  r(k+1) = r(k) + dt v(k+1/2).
class Simulation {
 public:
  Simulation(Body body, std::vector<PlacedEffect> effects, std::vector<PrescribedMotion> motions,
             const SimulationOptions& options);
  // Effects that each may act on any particle (kSpansParticleSets).
  Simulation(Body body, std::vector<std::unique_ptr<Effect>> effects, std::vector<PrescribedMotion> motions,
             const SimulationOptions& options);

  // The initial state: reference positions, velocities 0 (or as set by the caller before the
  // first step), masses from the materials, prescribed velocities applied.
  State& state() { return state_; }
  const State& state() const { return state_; }
  const Body& body() const { return body_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  const std::vector<PrescribedMotion>& motions() const { return motions_; }
  double time_step() const { return dt_; }  // s, the current step
  int step_changes() const { return step_changes_; }
  double compression_allowance() const { return compression_; }

  // Whether the bond groups may step alone (SimulationOptions::step_alone): the same
  // bits either way, so this only chooses the passes (tests compare the two).
  void allow_step_alone(bool on);
  bool steps_alone() const { return stepping_alone_; }
  // Advances one step. With measure, energies at the step's start time are recorded.
  void step(bool measure);
  // Bonds broken in the last step, at the step's start time.
  const std::vector<BreakEvent>& last_breaks() const { return breaks_; }
  const EnergyReading& energy() const { return energy_; }
  // Broken over original bonds per particle (Eq. 22).
  double fracture_density(std::size_t k) const;
  double max_fracture_density() const { return max_fracture_density_; }
  std::size_t broken_bonds() const { return broken_bonds_; }
  // The reaction of each prescribed motion at the last force evaluation, dyn.
  std::array<double, 2> reaction(std::size_t motion) const { return motions_[motion].reaction(state_); }
  // Everything a later step depends on: the state, the step and its history, the energy
  // bookkeeping and each effect's own state. A simulation assembled from the same scene and
  // restored continues bitwise as the saved one would have.
  void save(Archive& a) const { save_fields(*this, a); }
  // Throws Archive::Mismatch, naming the field, when the archive is of another body.
  void restore(const Archive& a) { restore_fields(*this, a); }
  // The fields save and restore carry: the state, the step's history, the books, each effect's.
  void transfer(Transfer& t);

 private:
  // Each step evaluates the effects phase by phase (EffectPhase), whatever order they came in;
  // effects_ and particle_sets_ take that order.
  void order_effects_by_phase(std::vector<PlacedEffect> effects);
  void initialise_state();
  // What a step's evaluation leaves for its books and its advance.
  struct Evaluation {
    bool advanced = false;     // the bonds' pass also wrote the next state (step_alone)
    std::int64_t runaway = 0;  // counted by that pass
    double dissipated = 0;     // erg, by the effects over this step
  };
  // The leapfrog of the coming drift, at the current step.
  KickDrift leapfrog() const;
  // The forces of every effect at the current positions (with the bonds' single pass when they
  // step alone, which without measure also writes the next state), and the breaks booked.
  Evaluation evaluate(bool measure);
  // Effects [first, last) add their forces; their dissipation is added to dissipated in order.
  void add_forces(std::size_t first, std::size_t last, ForceContext& ctx, double& dissipated);
  // The prescribed motions' work; with measure, the energies at the step's start time.
  void book(bool measure);
  // 1/2 m v(k-1/2) . v(k+1/2) summed, before the kick (docs/model.md 5).
  double kinetic_energy_at_step() const;
  // Kick and drift of every particle in place (KickDrift); the runaways.
  std::int64_t advance();
  // The same step for the effects with a body of their own (Effect::advance_own).
  void advance_own_bodies();
  // The next state the bonds' pass wrote becomes the state; the pass's runaways.
  std::int64_t take_next_state(const Evaluation& evaluation);
  // True when it shortened the step.
  bool guard_compression();
  [[noreturn]] void report_runaway(double vmax) const;
  void apply_breaks();
  // Every effect after the bonds adds nothing unless a bond breaks in the evaluation.
  bool others_idle() const;
  // The motions whose velocity changes (RampedVelocity): their constrained components get the
  // half-step velocity of the coming drift; with record_previous, the velocities they had go
  // into ramp_previous_ first.
  void set_ramp_velocities(bool record_previous);
  double kinetic_energy() const;
  double potential_energy() const;

  Body body_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<int> particle_sets_;  // per effect, for the stable step (stable_time_step)
  std::vector<std::size_t> own_bodies_;  // the effects with a body of their own
  std::vector<PrescribedMotion> motions_;
  SimulationOptions options_;
  double dt_;
  double previous_dt_ = 0;  // the last drift's step; 0 before the first step
  double compression_;
  int step_changes_ = 0;
  State state_;
  std::vector<BreakEvent> breaks_;
  bool stepping_alone_ = false;
  // The bond groups that step alone, effects [bonds_, bonds_end_) (after the Positions
  // effects), and their row passes.
  std::size_t bonds_ = 0, bonds_end_ = 0;
  std::vector<RowPass*> row_passes_;
  std::vector<std::size_t> ramped_;     // indices of the motions that are not constant
  std::vector<double> ramp_previous_;  // their held components' velocities before this step
  std::vector<double> next_x_, next_y_, next_vx_, next_vy_;  // the step_alone pass writes here
  std::vector<std::uint8_t> broken_per_particle_;
  std::size_t broken_bonds_ = 0;
  double max_fracture_density_ = 0;
  EnergyReading energy_;
  double external_work_ = 0;
  double last_power_ = 0;
  double released_ = 0;
  double dissipated_ = 0;
};

}  // namespace hlpm
