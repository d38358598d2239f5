#pragma once
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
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
class FrameRecorder final : public RunObserver {
 public:
  // Loads the renderer module and creates its GL context. Throws RenderError.
  // With resume, continues the frames of a stopped run after the last one its checkpoint counts.
  FrameRecorder(const FrameOptions& options, const Simulation& sim, const Archive* resume = nullptr);
  void on_sample(const Sample& sample, const Simulation& sim) override;
  void save(Archive& a) const override;
  // The final state, unless the last sample already showed it.
  void finish(const Simulation& sim);

  std::size_t frames() const { return frames_; }
  double seconds() const { return seconds_; }  // wall time spent rendering and writing
  const std::filesystem::path& directory() const { return dir_; }

 private:
  void write(const CrackReading& crack, const Simulation& sim);

  FrameOptions options_;
  std::filesystem::path dir_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<FrameRenderer> closeup_;
  std::ofstream index_;
  std::uintmax_t index_bytes_ = 0;  // of frames.csv, all flushed
  WorldRect bounds_;
  std::vector<double> density_;
  std::vector<std::uint32_t> bonds_;
  std::size_t frames_ = 0;
  std::int64_t next_frame_ = 0;  // index of the interval multiple the next frame waits for
  std::int64_t last_step_ = -1;  // state step of the last frame
  CrackReading last_crack_;
  double seconds_ = 0;
};

}  // namespace hlpm::render
