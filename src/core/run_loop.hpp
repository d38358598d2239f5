#pragma once
#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "core/crack_tracker.hpp"
#include "core/simulation.hpp"

namespace hlpm {

// When a run samples and when it stops (docs/model.md 6.1: 1 ms after the tip reaches x = 63 cm, or 12 ms).
struct RunControl {
  double end_time = 0;         // s
  double sample_interval = 0;  // s
  double speed_window = 0;     // s, over which the tip speed is taken
  std::optional<double> stop_tip_x, stop_tip_y;  // cm
  double stop_delay = 0;       // s
  // |energy balance error| a sample may reach before the run fails (0: no limit).
  double max_energy_error = 0;
};

// One sample of the run at an integer time.
struct Sample {
  std::int64_t step = 0;
  double time = 0;  // s
  CrackReading crack;
  double speed = 0;  // cm/s, of the projected length over the speed window
  EnergyReading energy;
  double max_fracture_density = 0;
  double grip_force = 0;  // dyn, mean magnitude of the prescribed motions' reactions
};

// What the crack did over the whole run (summary.json).
struct RunSummary {
  std::optional<double> crack_initiation_time;  // s, first bond of the main crack
  std::optional<double> first_break_time;       // s, first bond broken anywhere
  std::optional<double> cut_through_time;       // s, tip within r0 of the far edge
  std::optional<double> grip_force_drop_time;   // s, grip force below 10% of its peak
  std::optional<double> mean_crack_speed;       // cm/s, initiation to cut-through (or end)
  double max_crack_speed = 0;                   // cm/s
  double roughness = 0;                         // cm, at the end
  int microcracks_max = 0;
  double peak_grip_force = 0;  // dyn
  double max_abs_balance_error = 0;
  double min_bond_length_ratio = 1.0;  // shortest intact bond reached, r/r0
  std::int64_t steps = 0;
  double end_time = 0;   // s, of the last sample
  int step_changes = 0;  // times the compression guard shortened the step
  double final_dt = 0;   // s
  std::string failure;  // set when the run stopped on a SimulationFailure

  void transfer(Transfer& t) {
    t("crack_initiation_time", crack_initiation_time);
    t("first_break_time", first_break_time);
    t("cut_through_time", cut_through_time);
    t("grip_force_drop_time", grip_force_drop_time);
    t("mean_crack_speed", mean_crack_speed);
    t("max_crack_speed", max_crack_speed);
    t("roughness", roughness);
    t("microcracks_max", microcracks_max);
    t("peak_grip_force", peak_grip_force);
    t("max_abs_balance_error", max_abs_balance_error);
    t("min_bond_length_ratio", min_bond_length_ratio);
    t("steps", steps);
    t("end_time", end_time);
    t("step_changes", step_changes);
    t("final_dt", final_dt);
    t("failure", failure);
  }
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_sample(const Sample& sample, const Simulation& sim) = 0;
  // The bonds broken by each step that broke any, in slot order (sim is after the step).
  virtual void on_breaks(const std::vector<BreakEvent>&, const Simulation&) {}
  // What a resumed run needs to continue this observer's outputs (how much of each file
  // belongs to the run so far, counters). An observer lists these fields in a transfer() that
  // saves them here and restores them when it is built from the archive.
  virtual void save(Archive&) const {}
};

// Receives the run's checkpoints; the run loop decides when, the sink stores them.
class CheckpointSink {
 public:
  virtual ~CheckpointSink() = default;
  virtual void write(const Archive& archive) = 0;
};

struct RunExtras {
  const std::atomic<bool>* stop_requested = nullptr;
  // A checkpoint every interval of simulated time (0: none) and one when a stop is requested,
  // both taken between two steps; and one of the state a SimulationFailure left, marked by
  // an entry "failed".
  CheckpointSink* checkpoints = nullptr;
  double checkpoint_interval = 0;  // s
  // Continue the run that wrote this archive: the simulation, tracker and loop are restored
  // from it (observers restore themselves when they are built).
  const Archive* resume = nullptr;
};

// Drives a simulation to its end, sampling at the scene's interval. A stop request (a
// signal) ends the run after the current step, with a final sample. A SimulationFailure
// ends it too: the summary so far comes back with the failure's message.
RunSummary run(Simulation& sim, CrackTracker& tracker, const RunControl& control, RunObserver& observer,
               const std::atomic<bool>* stop_requested = nullptr);
// The same, with checkpoints and resumption. Throws Archive::Mismatch when the archive to
// resume from does not fit the simulation.
RunSummary run(Simulation& sim, CrackTracker& tracker, const RunControl& control, RunObserver& observer,
               const RunExtras& extras);

}  // namespace hlpm
