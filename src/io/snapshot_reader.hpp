#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/h5.hpp"

namespace hlpm {

// One snapshot of snapshots.h5, per particle in file order.
struct Snapshot {
  std::size_t index = 0;
  std::int64_t step = 0;
  double time = 0;                      // s
  std::vector<std::int64_t> grid_index;  // the particle's lattice grid point
  std::vector<double> position;          // x, y per particle, cm
  std::vector<double> velocity;          // x, y per particle, cm/s (half a step earlier)
  std::vector<double> fracture_density;
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> intact_pairs;  // two particle indices per intact bond
};

// Reads snapshots.h5 as SnapshotWriter wrote it. Only the snapshots the file counts as complete
// are offered: a file cut short by a crash reads up to its last whole snapshot.
class SnapshotReader {
 public:
  explicit SnapshotReader(const std::filesystem::path& path);
  std::size_t complete() const { return complete_; }
  const std::vector<double>& times() const { return times_; }  // s, of the complete snapshots
  // The complete snapshot nearest to time t (s); throws when there is none.
  std::size_t nearest(double t) const;
  Snapshot read(std::size_t index) const;

 private:
  h5::File file_;
  std::size_t complete_ = 0;
  std::vector<double> times_;
};

}  // namespace hlpm
