#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hlpm::render {

struct VideoResult {
  bool made = false;
  std::string note;  // what happened, for the user; set whether made or not
  std::vector<std::filesystem::path> files;
};

// Videos sized for a web page. The MP4 has every frame at the frame rate, at most kMp4Width px
// wide; the GIF is at most kGifWidth px wide and has every gif_step-th frame, at most
// kGifMaxFrames of them, at fps / gif_step, so that both last as long.
inline constexpr int kMp4Width = 1280;       // a 1080p frame becomes 1280x720
inline constexpr double kMp4BudgetBytes = 4.5e6;  // under 5 MB, the container included
inline constexpr int kGifWidth = 640;
inline constexpr std::size_t kGifMaxFrames = 90;  // about 95 kB a plate frame at 640 px: under 10 MB

struct VideoPlan {
  int mp4_maxrate_kbps = 0;  // the H.264 rate cap that holds the MP4 to kMp4BudgetBytes
  std::size_t gif_step = 2, gif_frames = 0;
  double gif_fps = 0;
};
VideoPlan plan_video(std::size_t frames, int frames_per_second);

// Assembles run_dir/frames/frame_%06d.png into run_dir/animation.mp4 (H.264, yuv420p, plays
// in browsers) and run_dir/animation.gif with ffmpeg ($HLPM_FFMPEG, else ffmpeg on PATH), each
// written beside its name and renamed once whole. Without ffmpeg, or when it fails, made is
// false and the note says why; frames are kept either way, and ffmpeg's messages go to
// run_dir/video.log.
VideoResult assemble_video(const std::filesystem::path& run_dir, int frames_per_second = 30);

// ffmpeg's path, or empty when there is none.
std::filesystem::path find_ffmpeg();

}  // namespace hlpm::render
