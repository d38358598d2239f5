#pragma once
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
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
  // Threads that draw, encode and write frames; 0: frame_threads_for(the solver's threads).
  int threads = 0;
};

// At most this many frame threads: a frame is a few milliseconds, so more only hold memory.
inline constexpr int kMaxFrameThreads = 4;

// The frame threads beside a solver on `solver_threads` threads: the cores it leaves free, plus
// one for its own core, which the extra threads use only while the run would otherwise wait
// for frames; at least 1, at most kMaxFrameThreads.
int frame_threads_for(int solver_threads);

// The region a fitted view holds for a whole run: the body as it starts, and where the
// prescribed motions will have taken their particles by end_time. Throws RenderError for an
// empty body.
WorldRect run_view_bounds(const Simulation& sim, double end_time);

// Feeds the renderer from the run: a frame at the first sample at or after each multiple of
// the interval, and one of the last state. Each frame is listed in frames/frames.csv with its
// time and crack reading, so scripts can pick frames by time or crack length.
//
// The run only copies what a frame shows (positions, fracture density, materials, intact bonds,
// the crack reading); frame threads draw and encode it, so the solver goes on meanwhile. The
// first frame thread takes every frame; the others only frames that would make the run wait
// (a full queue, or the last frames at the end). Frames are written in their order, whichever
// thread drew them, and a frame's bytes depend on its state alone, so the files are the same
// for any number of frame threads. At most kQueueDepth copies wait, so memory stays flat
// however slow the disk: a full queue makes the run wait. A frame's PNG appears whole or not at
// all, and its row in frames.csv only after it. A failure on a frame thread (a full disk) is
// thrown as RenderError from the next on_sample, save or finish, and no later frame is written.
class FrameRecorder final : public RunObserver {
 public:
  static constexpr std::size_t kQueueDepth = 2;

  // Loads the renderer module and starts the frame threads, each with its own renderers.
  // Throws RenderError.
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
  // Wall time the frame threads spent drawing and writing, summed over them.
  double thread_seconds() const;
  int threads() const { return static_cast<int>(threads_.size()); }
  const std::filesystem::path& directory() const { return dir_; }

 private:
  struct Job;
  void take(const CrackReading& crack, const Simulation& sim);
  void work(int thread);  // a frame thread
  // Whether frame thread `thread` takes the next waiting frame; under mutex_.
  bool takes_next(int thread) const;
  // Draws and encodes one frame into the job (its PNGs and its row of frames.csv).
  void draw(Job& job, FrameRenderer& renderer, FrameRenderer* closeup) const;
  // Writes the drawn frames whose turn has come, in order, unless another thread is; holds
  // `lock` on mutex_ on entry and exit.
  void write_in_order(std::unique_lock<std::mutex>& lock);
  void write(const Job& job);
  // Waits until every frame taken is written; rethrows a frame thread's failure.
  void drain() const;

  FrameOptions options_;
  std::filesystem::path dir_;
  std::ofstream index_;          // the writing frame thread only (writing_), once started
  WorldRect bounds_;
  std::size_t taken_ = 0;        // frames handed to the thread (the next frame's number)
  std::int64_t next_frame_ = 0;  // index of the interval multiple the next frame waits for
  std::int64_t last_step_ = -1;  // state step of the last frame
  CrackReading last_crack_;
  double seconds_ = 0;

  // Shared with the frame threads, under mutex_.
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<std::unique_ptr<Job>> queue_;           // waiting to be drawn
  std::map<std::size_t, std::unique_ptr<Job>> drawn_;  // by number, waiting for their turn to be written
  std::vector<std::unique_ptr<Job>> spare_;          // written, their buffers kept for the next frames
  int started_ = 0;       // frame threads whose renderers exist (or failure_ says why not)
  bool writing_ = false;  // a frame thread is writing frames
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::size_t written_ = 0;  // frames written (their rows in frames.csv), in order
  std::uintmax_t index_bytes_ = 0;  // of frames.csv, all flushed
  double thread_seconds_ = 0;

  std::vector<std::thread> threads_;
};

}  // namespace hlpm::render
