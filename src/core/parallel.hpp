#pragma once
#include <omp.h>

#include <cstddef>

namespace hlpm {

// Below this many grid points a step is a few tens of microseconds, and the two barriers of a
// parallel step cost more than they save (the 6,741-particle plate runs faster on one
// thread); on a busy machine a spinning thread waiting for a descheduled one makes it far
// worse. Smaller lattices therefore run their loops on the calling thread. The outputs do not
// depend on it: every sum has the same order either way.
inline constexpr std::size_t kMinParallelPoints = 32768;

inline bool parallel_worthwhile(std::size_t points) { return points >= kMinParallelPoints; }

// The loops over a lattice of this size will run on more than one thread.
inline bool runs_in_parallel(std::size_t points) { return parallel_worthwhile(points) && omp_get_max_threads() > 1; }

}  // namespace hlpm
