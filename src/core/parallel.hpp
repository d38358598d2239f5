#pragma once
#include <omp.h>

#include <cstddef>
#include <cstdlib>

namespace hlpm {

// Below this many grid points a step is a few tens of microseconds, and the two barriers of a
// parallel step cost more than they save (the 6,741-particle plate runs faster on one
// thread); on a busy machine a spinning thread waiting for a descheduled one makes it far
// worse. Smaller lattices therefore run their loops on the calling thread. The outputs do not
// depend on it: every sum has the same order either way.
inline constexpr std::size_t kMinParallelPoints = 32768;

// The threshold in force: kMinParallelPoints, or HLPM_MIN_PARALLEL_POINTS when set to a whole
// number. Only the tests set it, so that lattices of a thousand points split between threads
// and every thread-independence test exercises the split it claims to. Read once, at the
// first loop, so a run never changes it midway; anything but digits leaves the default.
inline std::size_t min_parallel_points() {
  static const std::size_t points = [] {
    const char* text = std::getenv("HLPM_MIN_PARALLEL_POINTS");
    if (text == nullptr || *text == '\0') return kMinParallelPoints;
    std::size_t v = 0;
    for (const char* c = text; *c != '\0'; ++c) {
      if (*c < '0' || *c > '9') return kMinParallelPoints;
      v = v * 10 + static_cast<std::size_t>(*c - '0');
    }
    return v;
  }();
  return points;
}

inline bool parallel_worthwhile(std::size_t points) { return points >= min_parallel_points(); }

// The loops over a lattice of this size will run on more than one thread.
inline bool runs_in_parallel(std::size_t points) { return parallel_worthwhile(points) && omp_get_max_threads() > 1; }

// How many threads the loops over a lattice of this size run on.
inline int threads_used(std::size_t points) { return runs_in_parallel(points) ? omp_get_max_threads() : 1; }

}  // namespace hlpm
