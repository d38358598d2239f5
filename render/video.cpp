#include "render/video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

extern char** environ;

namespace hlpm::render {

namespace fs = std::filesystem;

namespace {

// Runs a program with arguments (no shell), stdout and stderr appended to log; its exit code,
// or -1 with why set when it could not start or was killed.
int run_program(const fs::path& program, const std::vector<std::string>& args, const fs::path& log, std::string& why) {
  std::vector<char*> argv;
  std::string prog = program.string();
  argv.push_back(prog.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, prog.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    why = std::string("cannot start ") + prog + ": " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      why = std::string("waiting for ffmpeg: ") + std::strerror(errno);
      return -1;
    }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  why = "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  return -1;
}

// frame_000000.png, frame_000001.png, ... up to the first missing one: what ffmpeg's %06d reads.
std::size_t count_frames(const fs::path& dir) {
  std::size_t n = 0;
  char name[32];
  for (;; ++n) {
    std::snprintf(name, sizeof name, "frame_%06zu.png", n);
    std::error_code ec;
    if (!fs::is_regular_file(dir / name, ec)) return n;
  }
}

}  // namespace

fs::path find_ffmpeg() {
  if (const char* env = std::getenv("HLPM_FFMPEG"); env && *env) return access(env, X_OK) == 0 ? fs::path(env) : fs::path();
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

VideoResult assemble_video(const fs::path& run_dir, int fps) {
  VideoResult r;
  const fs::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) {
    r.note = "no video: ffmpeg was not found on PATH (install it, e.g. apt-get install ffmpeg); the frames are in " +
             (run_dir / "frames").string();
    return r;
  }
  const fs::path log = run_dir / "video.log";
  std::error_code ec;
  fs::remove(log, ec);
  const fs::path frames_dir = run_dir / "frames";
  const std::size_t frames = count_frames(frames_dir);
  if (frames == 0) {
    r.note = "no video: no frames in " + frames_dir.string();
    return r;
  }
  const VideoPlan plan = plan_video(frames, fps);
  const std::string input = (frames_dir / "frame_%06d.png").string();
  const std::string rate = std::to_string(fps);
  const fs::path mp4 = run_dir / "animation.mp4", gif = run_dir / "animation.gif";
  // Written beside their names and renamed: a video appears whole or not at all.
  const fs::path mp4_partial = mp4.string() + ".partial", gif_partial = gif.string() + ".partial";
  const std::string step = std::to_string(plan.gif_step), cap = std::to_string(plan.mp4_maxrate_kbps) + "k";
  // One ffmpeg reads the frames once for both videos.
  // MP4: yuv420p halves the chroma resolution, so H.264 needs even sides: pad by a pixel if
  // odd. The rate cap holds the file under its budget whatever the frames hold; crf decides
  // below it.
  // GIF: every gif_step-th frame at fps / gif_step, so it lasts as long as the MP4; a palette
  // made from the frames themselves keeps viridis' steps. Shrunk by averaging (area): lanczos'
  // ringing around the discs' edges adds colours, which on the plates' frames made the GIF a
  // third larger and took a fifth more of ffmpeg's time (docs/performance.md).
  const std::string graph =
      "[0:v]split[m][g];"
      "[m]scale='min(" + std::to_string(kMp4Width) + ",iw)':-2:flags=lanczos,pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white[mp4];"
      "[g]select='not(mod(n\\," + step + "))',scale='min(" + std::to_string(kGifWidth) +
      ",iw)':-1:flags=area,split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none[gif]";
  const std::vector<std::string> args = {
      "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i", input, "-filter_complex", graph,
      "-map", "[mp4]", "-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-maxrate", cap, "-bufsize", cap,
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", mp4_partial.string(),
      "-map", "[gif]", "-r", rate + "/" + step, "-f", "gif", gif_partial.string()};
  std::string why;
  const int rc = run_program(ffmpeg, args, log, why);
  if (rc == 0) fs::rename(mp4_partial, mp4, ec);
  if (rc == 0 && !ec) fs::rename(gif_partial, gif, ec);
  if (rc != 0 || ec) {
    const std::string failed = ec ? ec.message() : "";
    for (const fs::path& f : {mp4_partial, gif_partial, mp4}) fs::remove(f, ec);
    r.note = "no video: " +
             (rc < 0    ? why
              : rc != 0 ? "ffmpeg failed making the videos (exit " + std::to_string(rc) + "), see " + log.string()
                        : "renaming the videos in " + run_dir.string() + ": " + failed) +
             "; the frames are in " + frames_dir.string();
    return r;
  }
  r.files = {mp4, gif};
  fs::remove(log, ec);  // empty on success with -loglevel error
  r.made = true;
  r.note = "video: " + mp4.string() + ", " + gif.string();
  return r;
}

VideoPlan plan_video(std::size_t frames, int fps) {
  VideoPlan p;
  const double seconds = static_cast<double>(frames) / fps;
  // bufsize = maxrate: at most maxrate x (duration + 1 s) bits in all.
  p.mp4_maxrate_kbps = static_cast<int>(8.0 * kMp4BudgetBytes / 1000.0 / (seconds + 1.0));
  p.gif_step = std::max<std::size_t>(2, (frames + kGifMaxFrames - 1) / kGifMaxFrames);
  p.gif_frames = (frames + p.gif_step - 1) / p.gif_step;
  p.gif_fps = static_cast<double>(fps) / static_cast<double>(p.gif_step);
  return p;
}

}  // namespace hlpm::render
