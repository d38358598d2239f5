#include "io/snapshot_writer.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <sys/resource.h>
#include <sys/statvfs.h>

#include "core/version.hpp"
#include "io/run_directory.hpp"

namespace hlpm {

namespace fs = std::filesystem;
namespace L = snapshot_layout;

std::string snapshot_layout::particles_view(std::size_t snapshot) {
  return std::string(kViews) + "/particles_" + std::to_string(snapshot);
}
std::string snapshot_layout::bonds_view(std::size_t snapshot) {
  return std::string(kViews) + "/bonds_" + std::to_string(snapshot);
}

namespace {

using Clock = std::chrono::steady_clock;

struct Series {
  const char* group;
  const char* unit;  // of the value; nullptr: dimensionless
};
constexpr Series kVectorSeries[] = {{L::kPosition, "cm"}, {L::kVelocity, "cm s-1"}};
constexpr Series kScalarSeries[] = {{L::kFractureDensity, nullptr}, {L::kMaterial, nullptr}};

// Rows of intact bond pairs a chunk of the compressed series holds (32 KiB).
constexpr std::int64_t kPairRowsPerChunk = 4096;

std::string path_of(const char* group, const char* leaf) { return std::string(group) + "/" + leaf; }

// HDF5 cannot leave a file readable when a write fails half-way (a full disk, a file-size
// limit): the file's end recorded in its superblock lies past what was written. So room for a
// whole snapshot is checked before it is written, and a run that would fill the disk stops
// with the file as its last flush left it.
void ensure_room(const fs::path& file, std::uintmax_t bytes) {
  const std::uintmax_t need = 2 * bytes + (std::uintmax_t{1} << 20);  // chunks, metadata, margin
  std::error_code ec;
  const std::uintmax_t size = fs::exists(file, ec) ? fs::file_size(file, ec) : 0;
  struct statvfs fsinfo {};
  if (::statvfs(file.parent_path().c_str(), &fsinfo) == 0) {
    const std::uintmax_t free_bytes = static_cast<std::uintmax_t>(fsinfo.f_bavail) * fsinfo.f_frsize;
    if (free_bytes < need)
      throw h5::Error(file.string() + ": the disk is nearly full (" + std::to_string(free_bytes >> 20) +
                      " MiB free, a snapshot needs about " + std::to_string(need >> 20) +
                      " MiB); the file keeps its complete snapshots");
  }
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size + need > static_cast<std::uintmax_t>(limit.rlim_cur))
    throw h5::Error(file.string() + ": the next snapshot would pass the file-size limit (" +
                    std::to_string(static_cast<std::uintmax_t>(limit.rlim_cur)) + " bytes, File too large); " +
                    "the file keeps its complete snapshots");
}

}  // namespace

SnapshotWriter::SnapshotWriter(const fs::path& dir, const Simulation& sim, double interval,
                               const std::string& scene_name, const Archive* resume)
    : dir_(dir), interval_(interval) {
  const Body& body = sim.body();
  const TriangularLattice& lat = body.lattice;
  const std::size_t n = lat.size();
  std::vector<std::int32_t> grid_particle(n, -1);
  for (std::size_t k = 0; k < n; ++k)
    if (body.present(k)) {
      grid_particle[k] = static_cast<std::int32_t>(particles_.size());
      particles_.push_back(static_cast<std::uint32_t>(k));
    }
  slot_bond_.assign(kDirections * n, -1);
  for (int d = 0; d < kDirections; ++d)
    for (std::size_t k = 0; k < n; ++k) {
      if (!body.bond[d][k]) continue;
      const int j = static_cast<int>(k / static_cast<std::size_t>(lat.nx));
      const std::size_t kp =
          static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + lat.partner_offset(static_cast<BondDirection>(d), j));
      slot_bond_[static_cast<std::size_t>(d) * n + k] = static_cast<std::int32_t>(bond_pairs_.size() / 2);
      bond_pairs_.push_back(grid_particle[k]);
      bond_pairs_.push_back(grid_particle[kp]);
    }
  break_time_.assign(bond_pairs_.size() / 2, std::numeric_limits<double>::quiet_NaN());
  const fs::path path = dir / "snapshots.h5";
  const fs::path temporary = dir / "snapshots.h5.tmp";
  if (resume) restore_fields(*this, *resume, "snapshots/");
  // The file is built under a temporary name and renamed into place once it opens, so a run
  // stopped while it is made leaves no snapshots.h5 rather than one that does not open.
  try {
    create(temporary, sim, scene_name);
    if (resume) copy_complete_snapshots(path);
    file_->move_to(path);
  } catch (...) {
    file_.reset();
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
}

// A resumed run copies the snapshots its checkpoint counts from the file of the interrupted
// run into a fresh one, rather than cutting that file back: what a killed run wrote after its
// last complete flush (chunk index entries past the file's recorded end) is never read.
void SnapshotWriter::copy_complete_snapshots(const fs::path& from) {
  const h5::File old(from, h5::File::Mode::ReadOnly);
  h5::File& f = *file_;
  const hsize_t count = times_.size();
  for (const char* group : {L::kPosition, L::kVelocity, L::kFractureDensity, L::kMaterial}) {
    f.append(path_of(group, "step"), steps_);
    f.append(path_of(group, "time"), times_);
    const std::string value = path_of(group, "value");
    for (hsize_t s = 0; s < count; ++s) {
      if (std::string(group) == L::kMaterial)
        f.append(value, old.read_records<std::int32_t>(value, s, 1));
      else
        f.append(value, old.read_records<double>(value, s, 1));
    }
  }
  // Whole chunks of the intact bond rows at a time (the rows are padded to whole chunks).
  const hsize_t rows = static_cast<hsize_t>(pair_rows_), block = 64 * kPairRowsPerChunk;
  for (hsize_t first = 0; first < rows; first += block)
    f.append(L::kIntactPairs, old.read_records<std::int32_t>(L::kIntactPairs, first, std::min(block, rows - first)));
  f.append(L::kIntactOffset, pair_offsets_);
  f.append(L::kIntactCount, pair_counts_);
  f.flush();
  f.attribute(L::kParameters, L::kComplete, static_cast<std::int64_t>(count));
  f.flush();
}

void SnapshotWriter::create(const fs::path& path, const Simulation& sim, const std::string& scene_name) {
  const Body& body = sim.body();
  const hsize_t np = particles_.size();
  file_ = std::make_unique<h5::File>(path, h5::File::Mode::CreateForAppends);
  h5::File& f = *file_;
  f.group("/h5md");
  f.attribute("/h5md", "version", std::vector<std::int32_t>{1, 1});
  f.group("/h5md/author");
  f.attribute("/h5md/author", "name", std::string("hlpm"));
  f.group("/h5md/creator");
  f.attribute("/h5md/creator", "name", std::string("hlpm"));
  f.attribute("/h5md/creator", "version", std::string(hlpm_version()));
  f.group(L::kParticles);
  f.group("/particles/body/box");
  f.attribute("/particles/body/box", "dimension", std::int64_t{2});
  f.attribute("/particles/body/box", "boundary", std::vector<std::string>{"none", "none"});
  std::vector<std::int64_t> ids(particles_.begin(), particles_.end());
  f.write("/particles/body/id", ids, {}, true);
  for (const Series& s : kVectorSeries) {
    f.create_series<std::int64_t>(path_of(s.group, "step"), {}, false);
    f.create_series<double>(path_of(s.group, "time"), {}, false);
    // Deflate wins a third at most on coordinates and costs more than the rest of a snapshot.
    f.create_series<double>(path_of(s.group, "value"), {np, 2}, false);
    f.attribute(path_of(s.group, "value"), "unit", std::string(s.unit));
    f.attribute(path_of(s.group, "time"), "unit", std::string("s"));
  }
  for (const Series& s : kScalarSeries) {
    f.create_series<std::int64_t>(path_of(s.group, "step"), {}, false);
    f.create_series<double>(path_of(s.group, "time"), {}, false);
    if (std::string(s.group) == L::kMaterial)
      f.create_series<std::int32_t>(path_of(s.group, "value"), {np}, true);
    else
      f.create_series<double>(path_of(s.group, "value"), {np}, true);
    f.attribute(path_of(s.group, "time"), "unit", std::string("s"));
  }
  f.write(L::kBonds, bond_pairs_, {bond_pairs_.size() / 2, 2}, true);
  f.reference_attribute(L::kBonds, "particles_group", L::kParticles);
  // Rewritten whole at each snapshot that follows a break: plain, as deflate would cost more
  // than the 8 bytes a bond it saves once.
  f.write(L::kBreakTime, break_time_);
  f.attribute(L::kBreakTime, "unit", std::string("s"));
  f.group(L::kParameters);
  f.attribute(L::kParameters, "scene", scene_name);
  f.attribute(L::kParameters, "spacing_cm", body.lattice.spacing);
  std::vector<std::string> names;
  for (const Material& m : body.materials) names.push_back(m.name);
  f.attribute(L::kParameters, "material_names", names);
  f.attribute(L::kParameters, "velocity_time",
              std::string("the leapfrog's half-step velocity, half a step before the snapshot's time"));
  // 0 .. particles - 1: the XDMF's polyvertex topology names its vertices explicitly, which
  // every XDMF reader takes (an implicit one is not read alike by all).
  std::vector<std::int32_t> vertices(np);
  for (std::size_t p = 0; p < np; ++p) vertices[p] = static_cast<std::int32_t>(p);
  f.write(L::kVertices, vertices, {}, true);
  f.create_series<std::int32_t>(L::kIntactPairs, {2}, true, kPairRowsPerChunk);
  f.create_series<std::int64_t>(L::kIntactOffset, {}, false);
  f.create_series<std::int64_t>(L::kIntactCount, {}, false);
  f.attribute(L::kParameters, L::kComplete, std::int64_t{0});
  f.group(L::kViews);
  f.flush();
}

void SnapshotWriter::on_breaks(const std::vector<BreakEvent>& breaks, const Simulation&) {
  for (const BreakEvent& e : breaks) {
    const std::int32_t b = e.slot < slot_bond_.size() ? slot_bond_[e.slot] : -1;
    if (b < 0) continue;
    break_time_[static_cast<std::size_t>(b)] = e.time;
    breaks_changed_ = true;
  }
}

void SnapshotWriter::on_sample(const Sample& s, const Simulation& sim) {
  const double margin = 1e-3 * sim.time_step();
  if (s.time + margin < static_cast<double>(next_) * interval_) return;
  while (static_cast<double>(next_) * interval_ <= s.time + margin) ++next_;
  write(s, sim);
}

void SnapshotWriter::write(const Sample&, const Simulation& sim) {
  const auto t0 = Clock::now();
  const State& st = sim.state();
  const std::size_t np = particles_.size();
  ensure_room(dir_ / "snapshots.h5", np * (4 * sizeof(double) + sizeof(double) + sizeof(std::int32_t)) +
                                         break_time_.size() * (sizeof(double) + 2 * sizeof(std::int32_t)));
  std::vector<double> position(2 * np), velocity(2 * np), density(np);
  std::vector<std::int32_t> material(np);
  for (std::size_t p = 0; p < np; ++p) {
    const std::size_t k = particles_[p];
    position[2 * p] = st.x[k];
    position[2 * p + 1] = st.y[k];
    velocity[2 * p] = st.vx[k];
    velocity[2 * p + 1] = st.vy[k];
    density[p] = sim.fracture_density(k);
    material[p] = sim.body().material[k];
  }
  h5::File& f = *file_;
  const std::vector<std::int64_t> step{st.step};
  const std::vector<double> time{st.time};
  for (const char* group : {L::kPosition, L::kVelocity, L::kFractureDensity, L::kMaterial}) {
    f.append(path_of(group, "step"), step);
    f.append(path_of(group, "time"), time);
  }
  f.append(path_of(L::kPosition, "value"), position);
  f.append(path_of(L::kVelocity, "value"), velocity);
  f.append(path_of(L::kFractureDensity, "value"), density);
  f.append(path_of(L::kMaterial, "value"), material);

  // The bonds intact at this snapshot as rows of the pair list, so that each XDMF time step
  // shows them as lines: a slab of rows per snapshot. While no bond breaks, snapshots share
  // the previous slab.
  if (breaks_changed_ || pair_offsets_.empty()) {
    std::vector<std::int32_t> pairs;
    for (std::size_t b = 0; b < break_time_.size(); ++b)
      if (std::isnan(break_time_[b])) {
        pairs.push_back(bond_pairs_[2 * b]);
        pairs.push_back(bond_pairs_[2 * b + 1]);
      }
    const auto count = static_cast<std::int64_t>(pairs.size() / 2);
    // Padded with (-1, -1) rows to whole chunks: a compressed chunk is written only once.
    const std::int64_t padded = (count + kPairRowsPerChunk - 1) / kPairRowsPerChunk * kPairRowsPerChunk;
    pairs.resize(2 * static_cast<std::size_t>(padded), -1);
    f.append(L::kIntactPairs, pairs);
    pair_offsets_.push_back(pair_rows_);
    pair_counts_.push_back(count);
    pair_rows_ += padded;
    if (breaks_changed_) f.overwrite(L::kBreakTime, break_time_);
    breaks_changed_ = false;
  } else {
    pair_offsets_.push_back(pair_offsets_.back());
    pair_counts_.push_back(pair_counts_.back());
  }
  f.append(L::kIntactOffset, std::vector<std::int64_t>{pair_offsets_.back()});
  f.append(L::kIntactCount, std::vector<std::int64_t>{pair_counts_.back()});
  times_.push_back(st.time);
  steps_.push_back(st.step);
  // The count goes in by a flush of its own once its data is on the disk: a flush cut short
  // can leave anything it was writing, but not a count of records it had not written.
  f.flush();
  f.attribute(L::kParameters, L::kComplete, static_cast<std::int64_t>(times_.size()));
  f.flush();
  seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void SnapshotWriter::sync() const {
  if (breaks_changed_) file_->overwrite(L::kBreakTime, break_time_);
  write_views();
  file_->flush();
  write_xdmf();
}

void SnapshotWriter::write_views() const {
  const hsize_t np = particles_.size();
  for (; views_ < times_.size(); ++views_) {
    const hsize_t s = views_;
    const std::string group = L::particles_view(views_);
    file_->group(group);
    file_->view(group + "/position", path_of(L::kPosition, "value"), {s, 0, 0}, {1, np, 2}, {np, 2});
    file_->view(group + "/fracture_density", path_of(L::kFractureDensity, "value"), {s, 0}, {1, np}, {np});
    file_->view(group + "/material", path_of(L::kMaterial, "value"), {s, 0}, {1, np}, {np});
    const auto offset = static_cast<hsize_t>(pair_offsets_[views_]);
    const auto count = static_cast<hsize_t>(pair_counts_[views_]);
    file_->view(L::bonds_view(views_), L::kIntactPairs, {offset, 0}, {count, 2}, {count, 2});
  }
}

void SnapshotWriter::save(Archive& a) const {
  sync();
  save_fields(*this, a, "snapshots/");
}

void SnapshotWriter::transfer(Transfer& t) {
  t("break_time", break_time_);
  t("times", times_, Length::Any);
  t("steps", steps_, Length::Any);
  t("pair_offsets", pair_offsets_, Length::Any);
  t("pair_counts", pair_counts_, Length::Any);
  t("pair_rows", pair_rows_);
  t("next", next_);
  t("breaks_changed", breaks_changed_);
}

void SnapshotWriter::close() {
  if (!file_) return;
  sync();
  file_->close();
  file_.reset();
}

std::uintmax_t SnapshotWriter::file_bytes() const {
  std::error_code ec;
  const auto size = fs::file_size(dir_ / "snapshots.h5", ec);
  return ec ? 0 : size;
}

// XDMF 2 as ParaView reads it: a temporal collection of particle grids (polyvertex, with the
// fracture density and material) and one of bond grids (the intact bonds of each snapshot as
// two-node polylines), each array a view of one snapshot in snapshots.h5.
void SnapshotWriter::write_xdmf() const {
  const std::size_t np = particles_.size();
  const std::size_t n = times_.size();
  std::ostringstream x;
  x.precision(17);
  auto item = [&](const std::string& dims, const char* number, int precision, const std::string& dataset) {
    x << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">snapshots.h5:" << dataset << "</DataItem>\n";
  };
  const std::string points = std::to_string(np);
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n";
  x << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t s = 0; s < n; ++s) {
    const std::string view = L::particles_view(s);
    x << "      <Grid Name=\"particles_" << s << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << times_[s] << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << np << "\" NodesPerElement=\"1\">\n";
    item(points, "Int", 4, L::kVertices);
    x << "        </Topology>\n        <Geometry GeometryType=\"XY\">\n";
    item(points + " 2", "Float", 8, view + "/position");
    x << "        </Geometry>\n"
      << "        <Attribute Name=\"fracture_density\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item(points, "Float", 8, view + "/fracture_density");
    x << "        </Attribute>\n"
      << "        <Attribute Name=\"material\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item(points, "Int", 4, view + "/material");
    x << "        </Attribute>\n      </Grid>\n";
  }
  x << "    </Grid>\n";
  x << "    <Grid Name=\"bonds\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t s = 0; s < n; ++s) {
    const auto count = static_cast<std::size_t>(pair_counts_[s]);
    x << "      <Grid Name=\"bonds_" << s << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << times_[s] << "\"/>\n"
      << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << count << "\" NodesPerElement=\"2\">\n";
    item(std::to_string(count) + " 2", "Int", 4, L::bonds_view(s));
    x << "        </Topology>\n        <Geometry GeometryType=\"XY\">\n";
    item(points + " 2", "Float", 8, L::particles_view(s) + "/position");
    x << "        </Geometry>\n      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_file_atomically(dir_ / "snapshots.xdmf", x.str());
}

}  // namespace hlpm
