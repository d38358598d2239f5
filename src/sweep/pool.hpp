#pragma once
// The pool that runs a parameter study's runs: `jobs` at a time in a given order, each run to
// its end in one lane. `hlpm sweep` runs a point as an `hlpm run` process in a lane, `hlpm
// study` runs a case in-process there; what a run writes does not depend on the lane or on what
// runs beside it.
#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

namespace hlpm::sweep {

struct PoolTasks {
  // Runs task i to its end; false stops the pool taking new tasks (a failure).
  std::function<bool(std::size_t)> run;
  // True once no new task is to start (a stop request); the running ones end by themselves.
  std::function<bool()> stopping;
  // Called on the calling thread every tick_every while lanes run (progress); may be empty.
  std::function<void()> tick;
  std::chrono::milliseconds tick_every{10000};
};

// Runs the tasks of order, jobs at a time; with one job, on the calling thread. Returns when every
// lane has ended: all tasks run, or the pool stopped.
void run_pool(const std::vector<std::size_t>& order, int jobs, const PoolTasks& tasks);

// The order that starts the dearest first (cost: particle-steps), equal costs in their order.
std::vector<std::size_t> dearest_first(const std::vector<double>& cost);

}  // namespace hlpm::sweep
