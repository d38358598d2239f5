#pragma once
#include <chrono>
#include <cstdio>

#include "core/run_loop.hpp"

namespace hlpm::cli {

// Progress of a long run on stderr: a bar redrawn in place on a terminal, plain lines every
// few seconds otherwise (logs, CI), nothing with --quiet.
class Progress final : public RunObserver {
 public:
  Progress(double end_time_s, std::size_t particles, bool quiet);
  void on_sample(const Sample& s, const Simulation& sim) override;
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void print(const Sample& s, bool final_line);
  double end_time_;
  double particles_;
  bool quiet_, terminal_;
  Clock::time_point start_, last_print_;
  Sample last_;
  bool printed_ = false;
};

}  // namespace hlpm::cli
