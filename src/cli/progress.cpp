#include "cli/progress.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unistd.h>

namespace hlpm::cli {

Progress::Progress(double end_time_s, std::size_t particles, bool quiet)
    : end_time_(end_time_s), particles_(static_cast<double>(particles)), quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_print_(start_) {}

void Progress::on_sample(const Sample& s, const Simulation&) {
  last_ = s;
  if (quiet_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (terminal_ ? 0.2 : 10.0)) return;
  last_print_ = now;
  print(s, false);
}

void Progress::print(const Sample& s, bool final_line) {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double done = std::clamp(s.time / end_time_, 0.0, 1.0);
  const double steps_per_s = wall > 0 ? static_cast<double>(s.step + 1) / wall : 0.0;
  const double eta = done > 0 ? wall * (1.0 - done) / done : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "%8.3f / %.3f ms  %9.3g steps/s  %7.3g particle-steps/s  broken %zu  ETA %5.0f s",
                s.time * 1e3, end_time_ * 1e3, steps_per_s, steps_per_s * particles_, s.crack.broken_bonds,
                final_line ? 0.0 : eta);
  if (terminal_) {
    const int width = 24;
    const int filled = static_cast<int>(std::lround(done * width));
    std::string bar(1, '[');
    bar.append(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    bar.append("] ");
    std::fprintf(stderr, "\r%s%s%s", bar.c_str(), line, final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "hlpm: %s\n", line);
  }
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (!quiet_) print(last_, true);
}

}  // namespace hlpm::cli
