#include "core/run_loop.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hlpm {

namespace {

// Follows the samples for the run's summary and the windowed tip speed.
class CrackHistory {
 public:
  CrackHistory(const RunControl& control, double spacing, double far_edge)
      : control_(control), spacing_(spacing), far_edge_(far_edge) {}

  void add_breaks(const std::vector<BreakEvent>& breaks, bool main_grew) {
    if (!breaks.empty() && !summary.first_break_time) summary.first_break_time = breaks.front().time;
    if (main_grew && !summary.crack_initiation_time) summary.crack_initiation_time = breaks.front().time;
  }

  void add(Sample& s) {
    times_.push_back(s.time);
    lengths_.push_back(s.crack.length_projected);
    // Backward difference over the speed window (the nearest earlier sample).
    const double t0 = s.time - control_.speed_window;
    auto it = std::lower_bound(times_.begin(), times_.end(), t0 - 1e-12 * control_.speed_window);
    const std::size_t i0 = static_cast<std::size_t>(it - times_.begin());
    const std::size_t i1 = times_.size() - 1;
    if (i0 < i1) s.speed = (lengths_[i1] - lengths_[i0]) / (times_[i1] - times_[i0]);
    summary.max_crack_speed = std::max(summary.max_crack_speed, s.speed);
    summary.microcracks_max = std::max(summary.microcracks_max, s.crack.microcracks_ahead);
    summary.roughness = s.crack.roughness;
    summary.max_abs_balance_error = std::max(summary.max_abs_balance_error, std::abs(s.energy.balance_error()));
    if (s.grip_force > summary.peak_grip_force) summary.peak_grip_force = s.grip_force;
    if (!summary.grip_force_drop_time && summary.crack_initiation_time && s.grip_force < 0.1 * summary.peak_grip_force)
      summary.grip_force_drop_time = s.time;
    if (summary.crack_initiation_time && !initiated_) {
      initiated_ = true;
      initiation_length_ = s.crack.length_projected;
      initiation_time_ = s.time;
    }
    if (!summary.cut_through_time && s.crack.main_crack && s.crack.length_projected >= far_edge_ - spacing_)
      summary.cut_through_time = s.time;
    if (initiated_ && (!summary.cut_through_time || *summary.cut_through_time == s.time)) {
      const double dt = s.time - initiation_time_;
      if (dt > 0) summary.mean_crack_speed = (s.crack.length_projected - initiation_length_) / dt;
    }
  }

  void transfer(Transfer& t) {
    t("summary", summary);
    t("times", times_, Length::Any);
    t("lengths", lengths_, Length::Any);
    t("initiated", initiated_);
    t("initiation_length", initiation_length_);
    t("initiation_time", initiation_time_);
  }

  RunSummary summary;

 private:
  RunControl control_;
  double spacing_, far_edge_;
  std::vector<double> times_, lengths_;
  bool initiated_ = false;
  double initiation_length_ = 0;  // cm, at the first sample after initiation
  double initiation_time_ = 0;
};

// The run loop's own schedule between two steps.
struct Schedule {
  double end_time = 0;         // s, earlier once the stop condition is met
  double next_sample = 0;      // s
  bool stop_scheduled = false;
  std::size_t main_bonds_before = 0;  // the main crack's bonds after the last step
  double next_checkpoint = 0;  // s

  // The stop condition: once the main crack's tip reaches the scene's x (or y), the run ends
  // the stop delay later.
  void stop_after_tip(const Sample& s, const RunControl& control) {
    if (stop_scheduled || !s.crack.main_crack) return;
    if ((control.stop_tip_x && s.crack.tip_x >= *control.stop_tip_x) ||
        (control.stop_tip_y && s.crack.tip_y >= *control.stop_tip_y)) {
      stop_scheduled = true;
      end_time = std::min(end_time, s.time + control.stop_delay);
    }
  }

  void transfer(Transfer& t) {
    t("end_time", end_time);
    t("next_sample", next_sample);
    t("stop_scheduled", stop_scheduled);
    t("main_bonds_before", main_bonds_before);
    t("next_checkpoint", next_checkpoint);
  }
};

// The guard against a state that stayed finite but lost its energy: a step that carried bonds
// far past the compression range in one drift (the adaptive step shortens the steps after it,
// not that one) can multiply the energy and still look like a run.
void check_energy_balance(const Sample& s, const RunControl& control, double min_ratio, int step_changes) {
  if (!(control.max_energy_error > 0 && std::abs(s.energy.balance_error()) > control.max_energy_error)) return;
  std::ostringstream msg;
  msg << "step " << s.step << " (t = " << s.time * 1e3 << " ms): the energy balance error is "
      << s.energy.balance_error() << ", past time.max_energy_error = " << control.max_energy_error
      << " (shortest bond seen at a sample r/r0 = " << min_ratio << ", " << step_changes
      << " step changes so far); likely cause: a motion so violent that one step compressed bonds far past "
      << "the range the step was computed for: lower time.step_fraction or raise time.max_compression (both "
      << "shorten the step)";
  throw SimulationFailure(msg.str());
}

double grip_force(const Simulation& sim) {
  if (sim.motions().empty()) return 0.0;
  double sum = 0;
  for (std::size_t m = 0; m < sim.motions().size(); ++m) {
    const auto r = sim.reaction(m);
    sum += std::hypot(r[0], r[1]);
  }
  return sum / static_cast<double>(sim.motions().size());
}

}  // namespace

RunSummary run(Simulation& sim, CrackTracker& tracker, const RunControl& control, RunObserver& observer,
               const std::atomic<bool>* stop_requested) {
  RunExtras extras;
  extras.stop_requested = stop_requested;
  return run(sim, tracker, control, observer, extras);
}

RunSummary run(Simulation& sim, CrackTracker& tracker, const RunControl& control, RunObserver& observer,
               const RunExtras& extras) {
  CrackHistory history(control, sim.body().lattice.spacing, tracker.far_edge());
  Schedule plan;
  plan.end_time = control.end_time;
  plan.next_sample = sim.state().time;
  plan.next_checkpoint = sim.state().time + extras.checkpoint_interval;
  const bool checkpointing = extras.checkpoints != nullptr;
  const bool periodic = checkpointing && extras.checkpoint_interval > 0;

  if (extras.resume) {
    const Archive& a = *extras.resume;
    sim.restore(a);
    tracker.restore(a);
    restore_fields(history, a, "loop/");
    restore_fields(plan, a, "loop/");
  }

  // The whole run between two steps; the periodic schedule is saved as it stands after this
  // checkpoint, so a run resumed from it takes its next checkpoints where this one would.
  auto checkpoint = [&](bool failed) {
    Archive a;
    if (failed) a.put_int("failed", 1);
    sim.save(a);
    tracker.save(a);
    save_fields(history, a, "loop/");
    save_fields(plan, a, "loop/");
    observer.save(a);
    extras.checkpoints->write(a);
  };

  // One step, and a sample when one is due (at the first step at or past each multiple of the
  // interval, and at the last step); false when the run is over. Times are compared with a
  // margin of a thousandth of a step so that rounding in t never skips or doubles a sample.
  auto advance = [&]() {
    const double t = sim.state().time;
    const double margin = 1e-3 * sim.time_step();
    const bool interrupted = extras.stop_requested && extras.stop_requested->load(std::memory_order_relaxed);
    const bool last = t >= plan.end_time - margin || interrupted;
    if (periodic && !last && t >= plan.next_checkpoint - margin) {
      while (plan.next_checkpoint <= t + margin) plan.next_checkpoint += extras.checkpoint_interval;
      checkpoint(false);
    }
    // Interrupted: the checkpoint holds the run as it stood, before the extra final sample
    // below, so a resumed run goes on exactly as one never stopped.
    if (checkpointing && interrupted) checkpoint(false);
    const bool measure = t >= plan.next_sample - margin || last;
    const std::int64_t k = sim.state().step;
    sim.step(measure);
    for (const BreakEvent& e : sim.last_breaks()) tracker.add(e);
    if (!sim.last_breaks().empty()) observer.on_breaks(sim.last_breaks(), sim);
    const std::size_t main_bonds = tracker.main_crack_bonds();
    history.add_breaks(sim.last_breaks(), main_bonds > plan.main_bonds_before);
    plan.main_bonds_before = main_bonds;
    if (!measure) return true;
    while (plan.next_sample <= t + margin) plan.next_sample += control.sample_interval;
    for (const auto& e : sim.effects())
      history.summary.min_bond_length_ratio =
          std::min(history.summary.min_bond_length_ratio, e->sampled_min_length_ratio());
    history.summary.end_time = t;

    Sample s;
    s.step = k;
    s.time = t;
    s.crack = tracker.read();
    s.energy = sim.energy();
    s.max_fracture_density = sim.max_fracture_density();
    s.grip_force = grip_force(sim);
    history.add(s);
    observer.on_sample(s, sim);
    check_energy_balance(s, control, history.summary.min_bond_length_ratio, sim.step_changes());
    plan.stop_after_tip(s, control);
    return !last;
  };

  try {
    while (advance()) {
    }
  } catch (const SimulationFailure& e) {
    history.summary.failure = e.what();
    // The state the failure left, for inspection; the sink keeps it apart from the last good
    // checkpoint, which is the one to resume from.
    if (checkpointing) {
      try {
        checkpoint(true);
      } catch (const std::exception& write_error) {
        history.summary.failure += std::string("; the failed state was not saved: ") + write_error.what();
      }
    }
  }
  history.summary.steps = sim.state().step;
  history.summary.step_changes = sim.step_changes();
  history.summary.final_dt = sim.time_step();
  return history.summary;
}

}  // namespace hlpm
