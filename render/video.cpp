#include "render/video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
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
  const std::string input = (run_dir / "frames" / "frame_%06d.png").string();
  const std::string rate = std::to_string(fps);
  const fs::path mp4 = run_dir / "animation.mp4", gif = run_dir / "animation.gif";
  // yuv420p halves the chroma resolution, so H.264 needs even sides: pad by a pixel if odd.
  const std::vector<std::string> mp4_args = {
      "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i", input, "-vf",
      "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18",
      "-movflags", "+faststart", mp4.string()};
  // A palette made from the frames themselves keeps viridis' steps; half size keeps the file small.
  const std::vector<std::string> gif_args = {
      "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i", input, "-vf",
      "scale='min(960,iw)':-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none",
      gif.string()};
  std::string why;
  for (const auto& [file, args] : {std::pair{mp4, mp4_args}, std::pair{gif, gif_args}}) {
    const int rc = run_program(ffmpeg, args, log, why);
    if (rc != 0) {
      r.note = "no video: " + (rc < 0 ? why : "ffmpeg failed making " + file.filename().string() + " (exit " +
                                                  std::to_string(rc) + "), see " + log.string()) +
               "; the frames are in " + (run_dir / "frames").string();
      return r;
    }
    r.files.push_back(file);
  }
  fs::remove(log, ec);  // empty on success with -loglevel error
  r.made = true;
  r.note = "video: " + mp4.string() + ", " + gif.string();
  return r;
}

}  // namespace hlpm::render
