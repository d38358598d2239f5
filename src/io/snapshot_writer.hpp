#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/run_loop.hpp"
#include "io/h5.hpp"

namespace hlpm {

// Where snapshots.h5 keeps each part of a snapshot (H5MD 1.1, particles group "body").
namespace snapshot_layout {
inline constexpr const char* kParticles = "/particles/body";
inline constexpr const char* kPosition = "/particles/body/position";
inline constexpr const char* kVelocity = "/particles/body/velocity";
inline constexpr const char* kFractureDensity = "/particles/body/fracture_density";
inline constexpr const char* kMaterial = "/particles/body/material";
inline constexpr const char* kBonds = "/connectivity/bonds";
inline constexpr const char* kBreakTime = "/observables/bond_break_time";
inline constexpr const char* kParameters = "/parameters";
inline constexpr const char* kVertices = "/parameters/particle_vertices";
inline constexpr const char* kIntactPairs = "/parameters/intact_bond_pairs";
inline constexpr const char* kIntactOffset = "/parameters/intact_bond_offset";
inline constexpr const char* kIntactCount = "/parameters/intact_bond_count";
inline constexpr const char* kComplete = "complete_snapshots";  // attribute of /parameters
// Views of one snapshot each (virtual datasets, no data of their own) that snapshots.xdmf names.
inline constexpr const char* kViews = "/xdmf";
std::string particles_view(std::size_t snapshot);  // group: position, fracture_density, material
std::string bonds_view(std::size_t snapshot);      // the snapshot's intact bond pairs
}  // namespace snapshot_layout

// DIR/snapshots.h5 in the H5MD layout, a snapshot at the first sample at or after each multiple
// of the interval: positions, velocities, fracture density and material per particle as time
// series (step, time, value), the bonds once, and each bond's break time (NaN while intact).
// The file is made under a temporary name; after each snapshot it is flushed, and then
// /parameters@complete_snapshots counts it in a flush of its own, so a file cut short by a
// kill still opens and says which snapshot was the last whole one.
// DIR/snapshots.xdmf beside it lets ParaView open the run (particles, and the intact bonds of
// each snapshot) over time. It names a view of each snapshot rather than a hyperslab of the
// series: XDMF readers do not agree on hyperslabs (libXdmf 3 applies them in reversed
// dimension order).
class SnapshotWriter final : public RunObserver {
 public:
  // With resume, the snapshots the archive counts are copied from the file of the run so far
  // into a fresh one.
  SnapshotWriter(const std::filesystem::path& dir, const Simulation& sim, double interval,
                 const std::string& scene_name, const Archive* resume = nullptr);
  void on_sample(const Sample& s, const Simulation& sim) override;
  void on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) override;
  // Also brings the file and the XDMF up to date: a checkpoint's snapshots are on the disk.
  void save(Archive& a) const override;
  // The fields save carries and a resumed writer restores, under "snapshots/".
  void transfer(Transfer& t);
  void close();

  std::size_t snapshots() const { return times_.size(); }
  double seconds() const { return seconds_; }  // wall time spent writing
  std::uintmax_t file_bytes() const;

 private:
  void create(const std::filesystem::path& path, const Simulation& sim, const std::string& scene_name);
  void copy_complete_snapshots(const std::filesystem::path& from);
  void write(const Sample& s, const Simulation& sim);
  void sync() const;
  void write_views() const;
  void write_xdmf() const;

  std::filesystem::path dir_;
  double interval_;
  std::unique_ptr<h5::File> file_;
  std::vector<std::uint32_t> particles_;         // grid index of each particle, in file order
  std::vector<std::int32_t> slot_bond_;          // bond index of each slot, -1 none
  std::vector<std::int32_t> bond_pairs_;         // two particle indices per bond
  std::vector<double> break_time_;               // s, NaN while intact
  bool breaks_changed_ = false;
  std::vector<double> times_;
  std::vector<std::int64_t> steps_, pair_offsets_, pair_counts_;
  std::int64_t pair_rows_ = 0;
  std::int64_t next_ = 0;  // index of the interval multiple the next snapshot waits for
  double seconds_ = 0;
  // Snapshots that have their views; sync() adds the rest, as it brings the file up to date.
  mutable std::size_t views_ = 0;
};

}  // namespace hlpm
