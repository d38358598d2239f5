#include "render/frame_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/axial_bonds.hpp"
#include "render/module_loader.hpp"

namespace hlpm::render {

namespace fs = std::filesystem;

namespace {

std::string frame_name(const char* stem, std::size_t n) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.png", stem, n);
  return name;
}

}  // namespace

FrameRecorder::FrameRecorder(const FrameOptions& options, const Simulation& sim)
    : options_(options), dir_(options.run_dir / "frames") {
  if (!(options.interval > 0)) throw RenderError("the frame interval must be positive");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw RenderError(dir_.string() + ": " + ec.message());
  renderer_ = load_frame_renderer(options.settings);
  if (options.closeup_frames) {
    RenderSettings close = options.settings;
    close.layout = Layout::Single;
    if (close.view != ViewMode::Window) close.view = ViewMode::FollowTip;
    closeup_ = load_frame_renderer(close);
  }

  // One view for the whole run: the body now, and where the grips will have taken their rows.
  const State& s = sim.state();
  const Body& body = sim.body();
  const double r = 0.5 * body.lattice.spacing;
  bounds_ = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  auto include = [&](double x, double y) {
    bounds_.x0 = std::min(bounds_.x0, x - r);
    bounds_.x1 = std::max(bounds_.x1, x + r);
    bounds_.y0 = std::min(bounds_.y0, y - r);
    bounds_.y1 = std::max(bounds_.y1, y + r);
  };
  for (std::size_t k = 0; k < s.size(); ++k)
    if (body.present(k)) include(s.x[k], s.y[k]);
  const double travel = std::max(0.0, options.end_time - s.time);
  for (const PrescribedMotion& m : sim.motions())
    for (std::uint32_t k : m.particles()) include(s.x[k] + m.vx() * travel, s.y[k] + m.vy() * travel);
  if (!(bounds_.x1 >= bounds_.x0)) throw RenderError("the body has no particles to render");

  index_.open(dir_ / "frames.csv", std::ios::trunc);
  if (!index_) throw RenderError((dir_ / "frames.csv").string() + ": cannot write");
  index_ << "frame,file,time_ms,tip_x_cm,tip_y_cm,length_projected_cm,broken_bonds,max_fracture_density\n";
}

void FrameRecorder::on_sample(const Sample& sample, const Simulation& sim) {
  last_crack_ = sample.crack;
  const double due = static_cast<double>(next_frame_) * options_.interval;
  if (sample.time < due - 1e-9 * options_.interval) return;
  write(sample.crack, sim);
  next_frame_ = static_cast<std::int64_t>(std::floor(sample.time / options_.interval + 1e-9)) + 1;
}

void FrameRecorder::finish(const Simulation& sim) {
  if (sim.state().step != last_step_) write(last_crack_, sim);
  index_.close();
}

void FrameRecorder::write(const CrackReading& crack, const Simulation& sim) {
  const auto start = std::chrono::steady_clock::now();
  const State& s = sim.state();
  const Body& body = sim.body();
  density_.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) density_[k] = body.present(k) ? sim.fracture_density(k) : 0.0;

  FrameInput in;
  in.count = s.size();
  in.x = s.x.data();
  in.y = s.y.data();
  in.fracture_density = density_.data();
  in.material = body.material.data();
  in.particle_radius = 0.5 * body.lattice.spacing;
  in.time = s.time;
  in.title = options_.title;
  char caption[160];
  std::snprintf(caption, sizeof caption, "tip x = %.2f cm   %zu broken bonds", crack.tip_x, crack.broken_bonds);
  in.caption = caption;
  if (crack.main_crack) in.tip = std::array<double, 2>{crack.tip_x, crack.tip_y};
  in.fit_bounds = bounds_;
  if (options_.settings.bonds) {
    bonds_.clear();
    const TriangularLattice& L = body.lattice;
    for (const auto& effect : sim.effects()) {
      const auto* axial = dynamic_cast<const AxialBonds*>(effect.get());
      if (!axial) continue;
      for (int d = 0; d < kDirections; ++d)
        for (int j = 0; j < L.last_row(static_cast<BondDirection>(d)); ++j) {
          const auto cols = L.valid_columns(static_cast<BondDirection>(d), j);
          const std::ptrdiff_t off = L.partner_offset(static_cast<BondDirection>(d), j);
          for (int i = cols[0]; i < cols[1]; ++i) {
            const std::size_t k = L.index(i, j);
            if (!axial->intact(d, k)) continue;
            bonds_.push_back(static_cast<std::uint32_t>(k));
            bonds_.push_back(static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(k) + off));
          }
        }
    }
    in.bond_ends = bonds_.data();
    in.bond_count = bonds_.size() / 2;
  }

  const std::string file = frame_name("frame", frames_);
  renderer_->write_frame(in, dir_ / file);
  if (closeup_) closeup_->write_frame(in, dir_ / frame_name("closeup", frames_));
  char row[512];
  std::snprintf(row, sizeof row, "%zu,%s,%.9g,%.9g,%.9g,%.9g,%zu,%.9g\n", frames_, file.c_str(), s.time * 1e3,
                crack.tip_x, crack.tip_y, crack.length_projected, crack.broken_bonds, sim.max_fracture_density());
  index_ << row << std::flush;
  if (!index_) throw RenderError((dir_ / "frames.csv").string() + ": write failed");
  ++frames_;
  last_step_ = s.step;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace hlpm::render
