#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace hlpm::render {

struct VideoResult {
  bool made = false;
  std::string note;  // what happened, for the user; set whether made or not
  std::vector<std::filesystem::path> files;
};

// Assembles run_dir/frames/frame_%06d.png into run_dir/animation.mp4 (H.264, yuv420p, plays
// in browsers) and run_dir/animation.gif with ffmpeg ($HLPM_FFMPEG, else ffmpeg on PATH).
// Without ffmpeg, or when it fails, made is false and the note says why; frames are kept
// either way, and ffmpeg's messages go to run_dir/video.log.
VideoResult assemble_video(const std::filesystem::path& run_dir, int frames_per_second = 30);

// ffmpeg's path, or empty when there is none.
std::filesystem::path find_ffmpeg();

}  // namespace hlpm::render
