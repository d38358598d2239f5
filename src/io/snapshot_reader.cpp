#include "io/snapshot_reader.hpp"

#include <algorithm>
#include <cmath>

#include "io/snapshot_writer.hpp"

namespace hlpm {

namespace L = snapshot_layout;

SnapshotReader::SnapshotReader(const std::filesystem::path& path) : file_(path, h5::File::Mode::ReadOnly) {
  if (!file_.exists("h5md") || !file_.has_attribute(L::kParameters, L::kComplete))
    throw h5::Error(path.string() + ": not a snapshots file of hlpm (no h5md group or no complete_snapshots)");
  complete_ = static_cast<std::size_t>(std::max<std::int64_t>(0, file_.int_attribute(L::kParameters, L::kComplete)));
  const std::string time = std::string(L::kPosition) + "/time";
  const std::size_t stored = static_cast<std::size_t>(file_.shape(time).at(0));
  complete_ = std::min(complete_, stored);
  times_ = file_.read_records<double>(time, 0, complete_);
}

std::size_t SnapshotReader::nearest(double t) const {
  if (times_.empty()) throw h5::Error(file_.path().string() + ": holds no complete snapshot");
  std::size_t best = 0;
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (std::abs(times_[i] - t) < std::abs(times_[best] - t)) best = i;
  return best;
}

Snapshot SnapshotReader::read(std::size_t i) const {
  if (i >= complete_) throw h5::Error(file_.path().string() + ": snapshot " + std::to_string(i) + " is not complete");
  Snapshot s;
  s.index = i;
  s.time = times_[i];
  s.step = file_.read_records<std::int64_t>(std::string(L::kPosition) + "/step", i, 1).at(0);
  s.grid_index = file_.read<std::int64_t>("/particles/body/id");
  s.position = file_.read_records<double>(std::string(L::kPosition) + "/value", i, 1);
  s.velocity = file_.read_records<double>(std::string(L::kVelocity) + "/value", i, 1);
  s.fracture_density = file_.read_records<double>(std::string(L::kFractureDensity) + "/value", i, 1);
  s.material = file_.read_records<std::int32_t>(std::string(L::kMaterial) + "/value", i, 1);
  const auto offset = file_.read_records<std::int64_t>(L::kIntactOffset, i, 1).at(0);
  const auto count = file_.read_records<std::int64_t>(L::kIntactCount, i, 1).at(0);
  s.intact_pairs = file_.read_records<std::int32_t>(L::kIntactPairs, static_cast<hsize_t>(offset),
                                                   static_cast<hsize_t>(count));
  return s;
}

}  // namespace hlpm
