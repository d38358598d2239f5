#pragma once
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/run_loop.hpp"
#include "render/frame.hpp"
#include "render/frame_renderer.hpp"

namespace hlpm::render {

// The default frame interval, ms of simulated time: 20 frames per ms shows the brittle plate's
// crack crossing the strip in a dozen frames or more, and a 12 ms run is 240 frames, 8 s at 30 fps.
inline constexpr double kDefaultFrameIntervalMs = 0.05;

struct FrameOptions {
  std::filesystem::path run_dir;  // frames go to run_dir/frames/
  double interval = 0;            // s of simulated time between frames
  RenderSettings settings;
  // Also writes closeup_NNNNNN.png: the close-up alone at the full frame size.
  bool closeup_frames = false;
  std::string title;
  double end_time = 0;  // s; the fitted view holds the prescribed motions' travel until then
};

// The region a fitted view holds for a whole run: the body as it starts, and where the
// prescribed motions will have taken their particles by end_time. Throws RenderError for an
// empty body.
WorldRect run_view_bounds(const Simulation& sim, double end_time);

// Feeds the renderer from the run: a frame at the first sample at or after each multiple of
// the interval, and one of the last state. Each frame is listed in frames/frames.csv with its
// time and crack reading, so scripts can pick frames by time or crack length.
//
// The run only copies what a frame shows (positions, fracture density, materials, intact bonds,
// the crack reading); a thread of its own draws, encodes and writes it, so the solver goes on
// meanwhile. At most kQueueDepth copies wait, so memory stays flat however slow the disk: a
// full queue makes the run wait. A frame's PNG appears whole or not at all, and its row in
// frames.csv only after it. A failure on the frame thread (a full disk, GL) is thrown as
// RenderError from the next on_sample, save or finish, and no later frame is written.
class FrameRecorder final : public RunObserver {
 public:
  static constexpr std::size_t kQueueDepth = 2;

  // Loads the renderer module and creates its GL contexts (on the frame thread, which owns
  // them). Throws RenderError.
  // With resume, continues the frames of a stopped run after the last one its checkpoint counts.
  FrameRecorder(const FrameOptions& options, const Simulation& sim, const Archive* resume = nullptr);
  // Without finish (a run that stopped on an error): the frame being drawn is finished, the
  // waiting ones are dropped.
  ~FrameRecorder() override;
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  void on_sample(const Sample& sample, const Simulation& sim) override;
  // Waits for the frames taken so far, so that a checkpoint counts only frames on disk.
  void save(Archive& a) const override;
  // The fields save carries (index_bytes under the lock) and a resumed recorder restores.
  void transfer(Transfer& t);
  // The final state, unless the last sample already showed it; then waits for every frame.
  void finish(const Simulation& sim);

  std::size_t frames() const;  // written so far
  // Wall time the run spent on frames: copying the state, waiting for room in the queue and,
  // in finish, for the last frames.
  double seconds() const { return seconds_; }
  // Wall time the frame thread spent drawing and writing.
  double thread_seconds() const;
  const std::filesystem::path& directory() const { return dir_; }

 private:
  struct Job;
  void take(const CrackReading& crack, const Simulation& sim);
  void work();  // the frame thread
  // Draws, writes and lists one frame; the bytes of its row in frames.csv.
  std::size_t draw(const Job& job, FrameRenderer& renderer, FrameRenderer* closeup);
  // Waits until the thread has written every frame taken; rethrows its failure.
  void drain() const;

  FrameOptions options_;
  std::filesystem::path dir_;
  std::ofstream index_;          // frame thread only, once started
  WorldRect bounds_;
  std::size_t taken_ = 0;        // frames handed to the thread (the next frame's number)
  std::int64_t next_frame_ = 0;  // index of the interval multiple the next frame waits for
  std::int64_t last_step_ = -1;  // state step of the last frame
  CrackReading last_crack_;
  double seconds_ = 0;

  // Shared with the frame thread, under mutex_.
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<std::unique_ptr<Job>> queue_;  // waiting to be drawn
  std::vector<std::unique_ptr<Job>> spare_;  // drawn, their buffers kept for the next frames
  bool started_ = false;  // the renderers exist, or failure_ says why not
  bool busy_ = false;     // the thread holds a job
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::size_t written_ = 0;
  std::uintmax_t index_bytes_ = 0;  // of frames.csv, all flushed
  double thread_seconds_ = 0;

  std::thread thread_;
};

}  // namespace hlpm::render
