#include "core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/parallel.hpp"
#include "core/row_pass.hpp"
#include "core/stable_step.hpp"

namespace hlpm {

double EnergyReading::balance_error() const {
  const double scale = std::max({std::abs(external_work), std::abs(initial), 1e-300});
  return (kinetic + potential + released + dissipated - initial - external_work) / scale;
}

Simulation::Simulation(Body body, std::vector<PlacedEffect> effects, std::vector<PrescribedMotion> motions,
                       const SimulationOptions& options)
    : body_(std::move(body)),
      motions_(std::move(motions)),
      options_(options),
      dt_(options.time_step),
      compression_(options.max_compression) {
  order_effects_by_phase(std::move(effects));
  allow_step_alone(options_.step_alone);
  initialise_state();
  broken_per_particle_.assign(body_.lattice.size(), 0);
  for (std::size_t m = 0; m < motions_.size(); ++m)
    if (!motions_[m].constant_velocity()) ramped_.push_back(m);
}

namespace {
std::vector<PlacedEffect> spanning(std::vector<std::unique_ptr<Effect>> effects) {
  std::vector<PlacedEffect> placed;
  for (auto& e : effects) placed.push_back({std::move(e), kSpansParticleSets});
  return placed;
}
}  // namespace

Simulation::Simulation(Body body, std::vector<std::unique_ptr<Effect>> effects, std::vector<PrescribedMotion> motions,
                       const SimulationOptions& options)
    : Simulation(std::move(body), spanning(std::move(effects)), std::move(motions), options) {}

void Simulation::set_ramp_velocities(bool record_previous) {
  State& s = state_;
  if (record_previous) ramp_previous_.clear();
  for (std::size_t m : ramped_) {
    const PrescribedMotion& pm = motions_[m];
    if (record_previous)
      for (std::uint32_t k : pm.particles()) {
        if (pm.holds_x()) ramp_previous_.push_back(s.vx[k]);
        if (pm.holds_y()) ramp_previous_.push_back(s.vy[k]);
      }
    pm.set_step_velocity(s, s.time, dt_);
  }
}

void Simulation::allow_step_alone(bool on) {
  options_.step_alone = on;
  // Bond groups that all have a row pass, only Positions effects before them (their forces go
  // first, the pass adds onto them) and only AfterBreaks effects after them.
  bonds_ = 0;
  while (bonds_ < effects_.size() && effects_[bonds_]->phase() == EffectPhase::Positions) ++bonds_;
  bonds_end_ = bonds_;
  row_passes_.clear();
  while (bonds_end_ < effects_.size() && effects_[bonds_end_]->phase() == EffectPhase::Bonds) {
    if (RowPass* pass = effects_[bonds_end_]->row_pass()) row_passes_.push_back(pass);
    ++bonds_end_;
  }
  stepping_alone_ = on && bonds_end_ > bonds_ && row_passes_.size() == bonds_end_ - bonds_;
  for (std::size_t i = bonds_end_; i < effects_.size(); ++i)
    stepping_alone_ = stepping_alone_ && effects_[i]->phase() == EffectPhase::AfterBreaks;
  if (!stepping_alone_) row_passes_.clear();
}

bool Simulation::others_idle() const {
  for (std::size_t i = bonds_end_; i < effects_.size(); ++i)
    if (!effects_[i]->idle_without_breaks()) return false;
  return true;
}

void Simulation::order_effects_by_phase(std::vector<PlacedEffect> effects) {
  std::stable_sort(effects.begin(), effects.end(), [](const PlacedEffect& a, const PlacedEffect& b) {
    return a.effect->phase() < b.effect->phase();
  });
  for (PlacedEffect& e : effects) {
    if (e.effect->has_own_body()) own_bodies_.push_back(effects_.size());
    effects_.push_back(std::move(e.effect));
    particle_sets_.push_back(e.particle_set);
  }
}

void Simulation::initialise_state() {
  const TriangularLattice& lat = body_.lattice;
  state_.resize(lat.size());
  for (int j = 0; j < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i) {
      const std::size_t k = lat.index(i, j);
      state_.x[k] = lat.x(i, j);
      state_.y[k] = lat.y(j);
      if (!body_.present(k)) continue;
      const Material& m = body_.materials[static_cast<std::size_t>(body_.material[k])];
      state_.mass[k] = particle_mass(m.density, lat.spacing);
      state_.inv_mass_x[k] = state_.inv_mass_y[k] = 1.0 / state_.mass[k];
    }
  for (const PrescribedMotion& pm : motions_) pm.apply(state_);
}

double Simulation::fracture_density(std::size_t k) const {
  const int original = body_.original_bonds[k];
  return original > 0 ? static_cast<double>(broken_per_particle_[k]) / original : 0.0;
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < state_.size(); ++k)
    e += state_.mass[k] * (state_.vx[k] * state_.vx[k] + state_.vy[k] * state_.vy[k]);
  return 0.5 * e;
}

double Simulation::potential_energy() const {
  double e = 0;
  for (const auto& eff : effects_) e += eff->potential_energy(state_);
  return e;
}

void Simulation::apply_breaks() {
  for (const BreakEvent& b : breaks_) {
    for (std::size_t p : body_.lattice.bond_ends(b.slot)) {
      ++broken_per_particle_[p];
      max_fracture_density_ = std::max(max_fracture_density_, fracture_density(p));
    }
    released_ += b.energy - b.kept;
  }
  broken_bonds_ += breaks_.size();
}

KickDrift Simulation::leapfrog() const {
  // The kick spans half the step before and half the step after: dt with a fixed step, dt/2 at
  // the first step (Eq. 18), the variable-step leapfrog's mean once the guard has shortened it.
  return KickDrift{0.5 * (previous_dt_ + dt_), dt_, 0.5 * body_.lattice.spacing / dt_};
}

void Simulation::step(bool measure) {
  breaks_.clear();
  // A ramped motion's particles take their half-step velocity now, before the forces: the pass
  // that steps alone drifts them with it too.
  if (!ramped_.empty()) set_ramp_velocities(true);
  const Evaluation evaluation = evaluate(measure);
  const bool step_changed = guard_compression();
  // The shortened step's half-step velocity; the velocities before this step stay recorded.
  if (step_changed && !ramped_.empty()) set_ramp_velocities(false);
  book(measure);
  // The pass's advance stands unless the guard shortened the step or a break woke effects
  // after the bonds, whose forces it did not have.
  const bool advanced = evaluation.advanced && !step_changed && (bonds_end_ == effects_.size() || breaks_.empty());
  const std::int64_t runaway = advanced ? take_next_state(evaluation) : advance();
  if (runaway > 0) report_runaway(leapfrog().vmax);
  advance_own_bodies();
  dissipated_ += evaluation.dissipated;
  state_.time += dt_;
  previous_dt_ = dt_;
  ++state_.step;
}

void Simulation::add_forces(std::size_t first, std::size_t last, ForceContext& ctx, double& dissipated) {
  for (std::size_t i = first; i < last; ++i) {
    effects_[i]->add_forces(ctx);
    dissipated += effects_[i]->dissipated_last_step();
  }
}

Simulation::Evaluation Simulation::evaluate(bool measure) {
  State& s = state_;
  ForceContext ctx{s, breaks_, dt_};
  Evaluation out;
  // The bonds step alone (a plate's, a beam's until it breaks): forces, kick and drift in one
  // pass into the next arrays, the bond groups row by row together, onto the forces of the
  // Positions effects (a beam's rollers) evaluated first; a sample's step, or a step the guard
  // shortens, takes the usual kick and drift (advance) instead, from the state the pass left
  // untouched. The effects after the bonds (contact on an intact lattice) add nothing unless a
  // bond breaks; when one does, they add their forces to the pass's and the step takes the
  // usual kick and drift.
  if (stepping_alone_ && others_idle()) {
    const std::size_t n = s.size();
    for (auto* a : {&next_x_, &next_y_, &next_vx_, &next_vy_})
      if (a->size() != n) a->assign(n, 0.0);
    Advance advance{leapfrog(), next_x_.data(), next_y_.data(), next_vx_.data(), next_vy_.data(), 0};
    // Several groups add onto one another from zero, as their add_forces do.
    const bool onto = bonds_ > 0 || row_passes_.size() > 1;
    if (onto) {
      std::fill(s.fx.begin(), s.fx.end(), 0.0);
      std::fill(s.fy.begin(), s.fy.end(), 0.0);
      add_forces(0, bonds_, ctx, out.dissipated);
    }
    run_row_pass(row_passes_, body_.lattice.ny, ctx, measure ? nullptr : &advance, onto,
                 runs_in_parallel(body_.lattice.size()));
    for (std::size_t i = bonds_; i < bonds_end_; ++i) out.dissipated += effects_[i]->dissipated_last_step();
    if (!breaks_.empty()) add_forces(bonds_end_, effects_.size(), ctx, out.dissipated);
    out.advanced = !measure;
    out.runaway = advance.runaway;
  } else {
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    add_forces(0, effects_.size(), ctx, out.dissipated);
  }
  std::sort(breaks_.begin(), breaks_.end(), [](const BreakEvent& a, const BreakEvent& b) { return a.slot < b.slot; });
  apply_breaks();
  // The damage of softening bonds in reaching these positions, booked with this step's reading
  // as a break's released energy is.
  dissipated_ += ctx.dissipated;
  external_work_ += ctx.external_work;
  return out;
}

void Simulation::book(bool measure) {
  const State& s = state_;
  // Work of the prescribed motions by the trapezoid rule over the steps.
  double power = 0;
  for (const PrescribedMotion& pm : motions_) power += pm.power(s, s.time);
  if (s.step > 0) external_work_ += 0.5 * (last_power_ + power) * previous_dt_;
  last_power_ = power;
  if (!measure) return;
  energy_.time = s.time;
  energy_.kinetic = kinetic_energy_at_step();
  energy_.potential = potential_energy();
  energy_.external_work = external_work_;
  energy_.released = released_;
  energy_.dissipated = dissipated_;
  if (s.step == 0) energy_.initial = energy_.kinetic + energy_.potential;
}

double Simulation::kinetic_energy_at_step() const {
  // Kinetic energy at the integer time as 1/2 m v(k-1/2) . v(k+1/2): with the leapfrog this
  // makes the energy of a linear lattice an exact invariant, where the mean of the two
  // half-step energies errs by O((omega dt)^2) on the fastest modes. At the first step v(0)
  // itself is known. v(k+1/2) = v(k-1/2) + h a gives the product in one pass.
  const State& s = state_;
  const KickDrift step = leapfrog();
  const double ke_before = kinetic_energy();
  const double h = step.kick;
  const double* __restrict vx = s.vx.data();
  const double* __restrict vy = s.vy.data();
  const double* __restrict fx = s.fx.data();
  const double* __restrict fy = s.fy.data();
  const double* __restrict imx = s.inv_mass_x.data();
  const double* __restrict imy = s.inv_mass_y.data();
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(s.size());
  double cross = 0;
  for (std::ptrdiff_t k = 0; k < count; ++k)
    cross += s.mass[static_cast<std::size_t>(k)] * h * (vx[k] * fx[k] * imx[k] + vy[k] * fy[k] * imy[k]);
  // ke_before saw a ramped particle's new half-step velocity v+ (as the kick leaves it); its
  // share is 1/2 m v- . v+ (1/2 m v(0)^2 at the first step), from the velocity v- it had
  // before this step.
  double ramp_fix = 0;
  std::size_t r = 0;
  for (std::size_t m : ramped_) {
    const PrescribedMotion& pm = motions_[m];
    for (std::uint32_t k : pm.particles()) {
      for (int c = 0; c < 2; ++c) {
        if (!(c == 0 ? pm.holds_x() : pm.holds_y())) continue;
        const double now = c == 0 ? step.kicked(vx[k], fx[k], imx[k]) : step.kicked(vy[k], fy[k], imy[k]);
        const double before = ramp_previous_[r++];
        ramp_fix += 0.5 * s.mass[k] * (s.step == 0 ? before * before - now * now : before * now - now * now);
      }
    }
  }
  double own = 0;
  for (std::size_t i : own_bodies_) own += effects_[i]->own_kinetic_energy(step, s.step == 0);
  return (s.step == 0 ? ke_before : ke_before + 0.5 * cross) + ramp_fix + own;
}

void Simulation::advance_own_bodies() {
  const KickDrift step = leapfrog();
  for (std::size_t i : own_bodies_)
    if (effects_[i]->advance_own(step, state_.step == 0))
      throw SimulationFailure("step " + std::to_string(state_.step) + " (t = " + std::to_string(state_.time * 1e3) +
                              " ms): '" + effects_[i]->name() +
                              "' moves more than half a spacing in one step; likely cause: a contact stiffness or "
                              "speed too high for the time step");
}

std::int64_t Simulation::advance() {
  State& s = state_;
  const KickDrift step = leapfrog();
  double* __restrict x = s.x.data();
  double* __restrict y = s.y.data();
  double* __restrict vx = s.vx.data();
  double* __restrict vy = s.vy.data();
  const double* __restrict fx = s.fx.data();
  const double* __restrict fy = s.fy.data();
  const double* __restrict imx = s.inv_mass_x.data();
  const double* __restrict imy = s.inv_mass_y.data();
  const std::size_t n = s.size();
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(n);
  std::int64_t runaway = 0;
  // simd: the outlined parallel body loses the restrict qualifiers the vectoriser needs.
#pragma omp parallel for simd schedule(static) reduction(+ : runaway) if (parallel_worthwhile(n))
  for (std::ptrdiff_t k = 0; k < count; ++k)
    runaway += step(x[k], y[k], vx[k], vy[k], fx[k], fy[k], imx[k], imy[k], x[k], y[k], vx[k], vy[k]);
  return runaway;
}

std::int64_t Simulation::take_next_state(const Evaluation& evaluation) {
  State& s = state_;
  std::swap(s.x, next_x_);
  std::swap(s.y, next_y_);
  std::swap(s.vx, next_vx_);
  std::swap(s.vy, next_vy_);
  return evaluation.runaway;
}

bool Simulation::guard_compression() {
  const Effect* worst = nullptr;
  for (const auto& e : effects_)
    if (e->over_compressed()) worst = e.get();
  if (!worst) return false;
  // docs/model.md 2: the step was computed for bonds no shorter than (1 - c) r0. Past that, an adaptive
  // run widens c and shortens the step for the rest of the run (never back, which keeps the
  // run deterministic and the leapfrog symmetric between changes); otherwise it stops.
  double ratio = 1.0;
  for (const auto& e : effects_) {
    const double r = e->min_length_ratio(state_);
    if (r < ratio) {
      ratio = r;
      worst = e.get();
    }
  }
  const double needed = 1.0 - ratio;
  if (options_.adaptive && needed < options_.compression_limit) {
    compression_ = std::min(options_.compression_limit, std::max(compression_ + 0.05, needed + 0.05));
    for (const auto& e : effects_) e->set_compression_allowance(compression_);
    dt_ = options_.step_fraction * stable_time_step(effects_, particle_sets_);
    ++step_changes_;
    return true;
  }
  std::ostringstream msg;
  msg << "step " << state_.step << " (t = " << state_.time * 1e3 << " ms): a bond of '" << worst->name()
      << "' is compressed to r/r0 = " << ratio << ", below the " << 1.0 - compression_
      << " the time step was computed for; likely cause: compression past the allowed range ";
  if (options_.adaptive)
    msg << "(beyond the adaptive step's limit r/r0 = " << 1.0 - options_.compression_limit
        << ": the scene drives the lattice harder than the model holds)";
  else
    msg << "(raise time.max_compression, which shortens the step, or set time.adaptive = true)";
  throw SimulationFailure(msg.str());
}

void Simulation::report_runaway(double vmax) const {
  const State& s = state_;
  std::size_t k = 0;
  while (k < s.size() && std::abs(s.vx[k]) <= vmax && std::abs(s.vy[k]) <= vmax) ++k;
  if (k == s.size()) throw SimulationFailure("step " + std::to_string(s.step) + ": runaway state");
  const int i = static_cast<int>(k % static_cast<std::size_t>(body_.lattice.nx));
  const int j = static_cast<int>(k / static_cast<std::size_t>(body_.lattice.nx));
  const bool finite = std::isfinite(s.vx[k]) && std::isfinite(s.vy[k]) && std::isfinite(s.fx[k]) &&
                      std::isfinite(s.fy[k]) && std::isfinite(s.x[k]) && std::isfinite(s.y[k]);
  std::ostringstream msg;
  msg << "step " << s.step << " (t = " << s.time * 1e3 << " ms): particle " << k << " (column " << i << ", row " << j
      << ") ";
  if (finite)
    msg << "moves at v = (" << s.vx[k] << ", " << s.vy[k] << ") cm/s, more than half a spacing in one step ("
        << vmax << " cm/s)";
  else
    msg << "has a non-finite position, velocity or force";
  std::string bonds;
  for (const auto& e : effects_) {
    const std::string d = e->describe_particle(s, k);
    if (d.empty()) continue;
    if (!bonds.empty()) bonds += "; ";
    bonds += e->name() + ": " + d;
  }
  if (!bonds.empty()) msg << "; its bonds: " << bonds;
  double ratio = 1.0;
  for (const auto& e : effects_) ratio = std::min(ratio, e->min_length_ratio(s));
  msg << "; likely cause: ";
  if (s.inv_mass_x[k] == 0 && s.inv_mass_y[k] == 0 && s.mass[k] > 0)
    msg << "its prescribed velocity is too fast for the time step";
  else if (ratio < 1.0 - compression_)
    msg << "compression past the allowed range (shortest bond r/r0 = " << ratio << ", the step holds down to "
        << 1.0 - compression_ << ")";
  else
    msg << "the time step is too large for the stiffness reached (time.step_fraction = " << options_.step_fraction
        << ")";
  throw SimulationFailure(msg.str());
}

void Simulation::transfer(Transfer& t) {
  t("state", state_);
  Transfer sim = t.nested("simulation");
  sim("dt", dt_);
  sim("previous_dt", previous_dt_);
  sim("compression", compression_);
  sim("step_changes", step_changes_);
  sim("broken_per_particle", broken_per_particle_);
  sim("broken_bonds", broken_bonds_);
  sim("max_fracture_density", max_fracture_density_);
  sim("energy", energy_);
  sim("external_work", external_work_);
  sim("last_power", last_power_);
  sim("released", released_);
  sim("dissipated", dissipated_);
  for (std::size_t i = 0; i < effects_.size(); ++i) {
    Transfer effect = t.nested("effects/" + std::to_string(i) + "_" + effects_[i]->name());
    effects_[i]->transfer(effect);
  }
}

}  // namespace hlpm
