#include "render/frame_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/parallel.hpp"
#include "render/atomic_file.hpp"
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

int frame_threads_for(int solver_threads) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(cores - std::max(solver_threads, 1) + 1, 1, kMaxFrameThreads);
}

WorldRect run_view_bounds(const Simulation& sim, double end_time) {
  const State& s = sim.state();
  const Body& body = sim.body();
  const double r = 0.5 * body.lattice.spacing;
  WorldRect b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  auto include = [&](double x, double y) {
    b.x0 = std::min(b.x0, x - r);
    b.x1 = std::max(b.x1, x + r);
    b.y0 = std::min(b.y0, y - r);
    b.y1 = std::max(b.y1, y + r);
  };
  for (std::size_t k = 0; k < s.size(); ++k)
    if (body.present(k)) include(s.x[k], s.y[k]);
  for (const PrescribedMotion& m : sim.motions()) {
    const auto travel = m.displacement(s.time, std::max(s.time, end_time));
    for (std::uint32_t k : m.particles()) include(s.x[k] + travel[0], s.y[k] + travel[1]);
  }
  if (!(b.x1 >= b.x0)) throw RenderError("the body has no particles to render");
  return b;
}

// What one frame shows, copied from the run so the solver can go on while it is drawn.
struct FrameRecorder::Job {
  std::size_t number = 0;
  std::vector<double> x, y, density;
  std::vector<std::int16_t> material;
  std::vector<std::uint32_t> bonds;
  double particle_radius = 0, time = 0, max_fracture_density = 0;
  CrackReading crack;
  // Drawn: the PNGs' bytes and the row of frames.csv.
  std::vector<std::uint8_t> frame_png, closeup_png;
  std::string row;
};

FrameRecorder::FrameRecorder(const FrameOptions& options, const Simulation& sim, const Archive* resume)
    : options_(options), dir_(options.run_dir / "frames") {
  if (!(options.interval > 0)) throw RenderError("the frame interval must be positive");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw RenderError(dir_.string() + ": " + ec.message());

  // One view for the whole run.
  bounds_ = run_view_bounds(sim, options.end_time);

  const fs::path index = dir_ / "frames.csv";
  if (resume) {
    restore_fields(*this, *resume, "frames/");
    written_ = taken_;
    fs::resize_file(index, index_bytes_, ec);
    if (ec) throw RenderError(index.string() + ": cannot resume: " + ec.message());
    // Frames the stopped run wrote after its checkpoint are written again; none may outlive it.
    for (std::size_t f = taken_;; ++f) {
      const bool a_frame = fs::remove(dir_ / frame_name("frame", f), ec);
      const bool a_closeup = fs::remove(dir_ / frame_name("closeup", f), ec);
      if (!a_frame && !a_closeup) break;
    }
    index_.open(index, std::ios::app);
    if (!index_) throw RenderError(index.string() + ": cannot write");
  } else {
    index_.open(index, std::ios::trunc);
    if (!index_) throw RenderError(index.string() + ": cannot write");
    const std::string header =
        "frame,file,time_ms,tip_x_cm,tip_y_cm,length_projected_cm,broken_bonds,max_fracture_density\n";
    index_ << header << std::flush;
    index_bytes_ = header.size();
  }

  // Each frame thread creates its renderers; a failure to load the module or create them is
  // thrown here.
  const int n = options.threads > 0 ? std::min(options.threads, kMaxFrameThreads)
                                    : frame_threads_for(threads_used(sim.state().size()));
  for (int t = 0; t < n; ++t) threads_.emplace_back([this, t] { work(t); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this, n] { return started_ == n; });
  if (failure_) {
    stopping_ = true;
    lock.unlock();
    changed_.notify_all();
    for (std::thread& t : threads_) t.join();
    threads_.clear();
    std::rethrow_exception(failure_);
  }
}

FrameRecorder::~FrameRecorder() {
  if (threads_.empty()) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

bool FrameRecorder::takes_next(int thread) const {
  if (queue_.empty()) return false;
  return thread == 0 || stopping_ || queue_.size() >= kQueueDepth;
}

void FrameRecorder::work(int thread) {
  std::unique_ptr<FrameRenderer> renderer, closeup;
  try {
    renderer = load_frame_renderer(options_.settings);
    if (options_.closeup_frames) {
      RenderSettings close = options_.settings;
      close.layout = Layout::Single;
      if (close.view != ViewMode::Window) close.view = ViewMode::FollowTip;
      closeup = load_frame_renderer(close);
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::current_exception();
    ++started_;
    changed_.notify_all();
    return;
  }
  std::unique_lock lock(mutex_);
  ++started_;
  changed_.notify_all();
  for (;;) {
    changed_.wait(lock, [&] { return failure_ || takes_next(thread) || (stopping_ && queue_.empty()); });
    if (failure_ || queue_.empty()) return;  // stopping, every frame taken drawn
    std::unique_ptr<Job> job = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();  // room in the queue
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr failed;
    try {
      draw(*job, *renderer, closeup.get());
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    thread_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (failed) {
      // No frame after a failed one: the run stops at its next sample.
      if (!failure_) failure_ = failed;
      queue_.clear();
      changed_.notify_all();
      return;
    }
    const std::size_t number = job->number;
    drawn_.emplace(number, std::move(job));
    write_in_order(lock);
  }
}

void FrameRecorder::write_in_order(std::unique_lock<std::mutex>& lock) {
  if (writing_) return;  // that thread writes this frame too when its turn comes
  writing_ = true;
  for (auto next = drawn_.find(written_); next != drawn_.end() && !failure_; next = drawn_.find(written_)) {
    std::unique_ptr<Job> job = std::move(next->second);
    drawn_.erase(next);
    lock.unlock();
    std::exception_ptr failed;
    try {
      write(*job);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    if (failed) {
      if (!failure_) failure_ = failed;
      queue_.clear();
      break;
    }
    ++written_;
    index_bytes_ += job->row.size();
    spare_.push_back(std::move(job));
  }
  writing_ = false;
  changed_.notify_all();
}

void FrameRecorder::draw(Job& job, FrameRenderer& renderer, FrameRenderer* closeup) const {
  FrameInput in;
  in.count = job.x.size();
  in.x = job.x.data();
  in.y = job.y.data();
  in.fracture_density = job.density.data();
  in.material = job.material.data();
  in.particle_radius = job.particle_radius;
  in.time = job.time;
  in.title = options_.title;
  const CrackReading& crack = job.crack;
  char caption[160];
  // A body without a notch has no main crack until one starts near the mouth (docs/model.md 5).
  if (crack.main_crack)
    std::snprintf(caption, sizeof caption, "tip x = %.2f cm   %zu broken bonds", crack.tip_x, crack.broken_bonds);
  else
    std::snprintf(caption, sizeof caption, "no main crack   %zu broken bonds", crack.broken_bonds);
  in.caption = caption;
  if (crack.main_crack) in.tip = std::array<double, 2>{crack.tip_x, crack.tip_y};
  in.fit_bounds = bounds_;
  if (options_.settings.bonds) {
    in.bond_ends = job.bonds.data();
    in.bond_count = job.bonds.size() / 2;
  }
  renderer.encode_frame(in, job.frame_png);
  if (closeup) closeup->encode_frame(in, job.closeup_png);
  char row[512];
  std::snprintf(row, sizeof row, "%zu,%s,%.9g,%.9g,%.9g,%.9g,%zu,%.9g\n", job.number,
                frame_name("frame", job.number).c_str(), job.time * 1e3, crack.tip_x, crack.tip_y,
                crack.length_projected, crack.broken_bonds, job.max_fracture_density);
  job.row = row;
}

void FrameRecorder::write(const Job& job) {
  write_file_atomically(dir_ / frame_name("frame", job.number), job.frame_png.data(), job.frame_png.size());
  if (options_.closeup_frames)
    write_file_atomically(dir_ / frame_name("closeup", job.number), job.closeup_png.data(), job.closeup_png.size());
  index_ << job.row << std::flush;
  if (!index_) throw RenderError((dir_ / "frames.csv").string() + ": write failed");
}

void FrameRecorder::drain() const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return failure_ || written_ == taken_; });
  if (failure_) std::rethrow_exception(failure_);
}

void FrameRecorder::save(Archive& a) const {
  drain();
  std::lock_guard lock(mutex_);
  save_fields(*this, a, "frames/");
}

void FrameRecorder::transfer(Transfer& t) {
  t("index_bytes", index_bytes_);
  t("count", taken_);
  t("next", next_frame_);
  t("last_step", last_step_);
  t("last_crack", last_crack_);
}

void FrameRecorder::on_sample(const Sample& sample, const Simulation& sim) {
  last_crack_ = sample.crack;
  const double due = static_cast<double>(next_frame_) * options_.interval;
  if (sample.time < due - 1e-9 * options_.interval) return;
  take(sample.crack, sim);
  next_frame_ = static_cast<std::int64_t>(std::floor(sample.time / options_.interval + 1e-9)) + 1;
}

void FrameRecorder::finish(const Simulation& sim) {
  if (sim.state().step != last_step_) take(last_crack_, sim);
  const auto start = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  index_.close();
  if (failure_) std::rethrow_exception(failure_);
}

std::size_t FrameRecorder::frames() const {
  std::lock_guard lock(mutex_);
  return written_;
}

double FrameRecorder::thread_seconds() const {
  std::lock_guard lock(mutex_);
  return thread_seconds_;
}

void FrameRecorder::take(const CrackReading& crack, const Simulation& sim) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Job> job;
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return failure_ || queue_.size() < kQueueDepth; });
    if (failure_) std::rethrow_exception(failure_);
    if (!spare_.empty()) {
      job = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  if (!job) job = std::make_unique<Job>();
  const State& s = sim.state();
  const Body& body = sim.body();
  job->number = taken_;
  job->x.assign(s.x.begin(), s.x.end());
  job->y.assign(s.y.begin(), s.y.end());
  job->density.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) job->density[k] = body.present(k) ? sim.fracture_density(k) : 0.0;
  job->material.assign(body.material.begin(), body.material.end());
  job->bonds.clear();
  if (options_.settings.bonds)
    for (const auto& effect : sim.effects()) effect->append_intact_bonds(job->bonds);
  job->particle_radius = 0.5 * body.lattice.spacing;
  job->time = s.time;
  job->max_fracture_density = sim.max_fracture_density();
  job->crack = crack;
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(job));
  }
  changed_.notify_all();
  ++taken_;
  last_step_ = s.step;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace hlpm::render
