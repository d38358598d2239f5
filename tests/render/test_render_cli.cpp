#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "render/png_io.hpp"

namespace fs = std::filesystem;

namespace {

// A 4 x 1 cm notched strip: a run of a few thousand steps.
const char* kScene = R"(name = "tiny_strip"
[lattice]
spacing_cm = 0.2
[[material]]
name = "brittle"
p = 7
q = 14
youngs_modulus_GPa = 150.706
density_g_cm3 = 2.0
[[region]]
material = "brittle"
x_cm = [0.0, 4.0]
rows = [0, 6]
[[notch]]
above_row = 3
x_cm = [0.0, 0.6]
[[grip]]
edge = "top"
velocity_cm_s = [0.0, 400.0]
[[grip]]
edge = "bottom"
velocity_cm_s = [0.0, -400.0]
[time]
end_ms = 0.1
[output]
sample_interval_ms = 0.01
)";

struct Result {
  int rc;
  std::string err;
};

fs::path scene_dir(const std::string& name, const std::string& extra = "") {
  const fs::path d = fs::temp_directory_path() / ("hlpm_test_render_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "scene.toml") << kScene << extra;
  return d;
}

// Runs hlpm in a clean environment: no DISPLAY, and ld.so listing every library it maps.
Result run_hlpm(const fs::path& dir, const std::string& args, const std::string& env = "") {
  const std::string cmd = "env -u DISPLAY LD_DEBUG=files " + env + " '" HLPM_BINARY "' run '" + (dir / "scene.toml").string() +
                          "' --out '" + (dir / "run").string() + "' --force --threads 1 " + args + " 2> '" + (dir / "stderr.txt").string() +
                          "' > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(dir / "stderr.txt");
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

bool mentions(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::vector<char> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ffmpeg and ffprobe are dependencies (scripts/install-deps.sh): a video test without them
// fails, so that CI cannot take a missing ffmpeg for a passing video.
void require_ffmpeg() {
  INFO("ffmpeg and ffprobe are needed (scripts/install-deps.sh installs them)");
  REQUIRE(std::system("command -v ffmpeg > /dev/null 2>&1 && command -v ffprobe > /dev/null 2>&1") == 0);
}

// ffprobe's csv line of the first video stream's entries (frames counted by decoding) of
// run_dir/file; scratch holds its output.
std::string probe_stream(const fs::path& run_dir, const std::string& file, const std::string& entries,
                         const fs::path& scratch) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=" + entries +
                          " -of csv=p=0 '" + (run_dir / file).string() + "' > '" + scratch.string() + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream result(scratch);
  std::string text;
  std::getline(result, text);
  return text;
}

}  // namespace

TEST_CASE("render: a run without frames neither loads the renderer nor libpng", "[render][cli]") {
  const fs::path d = scene_dir("no_frames");
  const Result r = run_hlpm(d, "");
  INFO(r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0));
  REQUIRE(r.rc == 0);
  CHECK_FALSE(mentions(r.err, "libhlpm_render"));
  CHECK_FALSE(mentions(r.err, "libpng"));
  CHECK_FALSE(fs::exists(d / "run" / "frames"));
}

TEST_CASE("render: --frames-every writes frames at the interval and the last state, without a display", "[render][cli]") {
  const fs::path d = scene_dir("frames");
  const Result r = run_hlpm(d, "--frames-every 0.02 --frame-size 400x300");
  INFO(r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0));
  REQUIRE(r.rc == 0);
  // The check above is meaningful: with frames, the renderer is mapped.
  CHECK(mentions(r.err, "libhlpm_render"));
  const fs::path frames = d / "run" / "frames";
  const auto img = hlpm::render::read_png(frames / "frame_000000.png");
  CHECK(img.width == 400);
  CHECK(img.height == 300);
  // Frames at the first sample at or after each multiple of 0.02 ms, and the last state.
  std::ifstream index(frames / "frames.csv");
  std::string header;
  std::getline(index, header);
  REQUIRE(mentions(header, "time_ms"));
  std::vector<double> times;
  for (std::string line; std::getline(index, line);) {
    std::stringstream row(line);
    std::string frame, file, time;
    std::getline(row, frame, ',');
    std::getline(row, file, ',');
    std::getline(row, time, ',');
    CHECK(fs::exists(frames / file));
    times.push_back(std::stod(time));
  }
  // Samples come every 0.01 ms: frame i is the first sample at or after 0.02 i ms, so it lies
  // less than one sample past it; the 0.1 ms frame is also the last state. A frame at every
  // sample would give 11 frames 0.01 ms apart.
  CHECK(times.size() == 6);
  for (std::size_t i = 0; i < times.size(); ++i) {
    INFO("frame " << i << " at " << times[i] << " ms");
    CHECK(times[i] >= 0.02 * static_cast<double>(i) - 1e-9);
    CHECK(times[i] < 0.02 * static_cast<double>(i) + 0.01);
  }
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(frames)) pngs += e.path().extension() == ".png" ? 1 : 0;
  CHECK(pngs == times.size());
  CHECK(times.back() > 0.099);
}

TEST_CASE("render: frames are the same bytes for any number of frame threads", "[render][cli]") {
  // Frames at every sample, close-ups too: with three threads, frames are drawn out of order
  // and must still be written in order, the same bytes as with one.
  std::vector<std::vector<char>> files[2];
  const char* threads[] = {"1", "3"};
  for (int t = 0; t < 2; ++t) {
    const fs::path d = scene_dir(std::string("frame_threads_") + threads[t]);
    const Result r = run_hlpm(d, std::string("--frames-every 0.01 --frame-size 400x300 --closeup-frames --frame-threads ") +
                                     threads[t]);
    INFO(r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0));
    REQUIRE(r.rc == 0);
    const fs::path frames = d / "run" / "frames";
    for (std::size_t f = 0;; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", f);
      if (!fs::exists(frames / name)) break;
      std::snprintf(name, sizeof name, "%06zu.png", f);
      files[t].push_back(read_bytes(frames / ("frame_" + std::string(name))));
      files[t].push_back(read_bytes(frames / ("closeup_" + std::string(name))));
    }
    files[t].push_back(read_bytes(frames / "frames.csv"));
  }
  CHECK(files[0].size() == 2 * 11 + 1);
  CHECK(files[0] == files[1]);
}

TEST_CASE("render: frames from the scene's output section", "[render][cli]") {
  const fs::path d = scene_dir("scene_frames", "frames_every_ms = 0.05\nframe_size = [320, 200]\n[render]\nlayout = \"single\"\n");
  const Result r = run_hlpm(d, "");
  REQUIRE(r.rc == 0);
  CHECK(fs::exists(d / "run" / "frames" / "frame_000002.png"));
  CHECK(hlpm::render::read_png(d / "run" / "frames" / "frame_000000.png").width == 320);
}

TEST_CASE("render: bad frame settings are input errors", "[render][cli]") {
  {
    const fs::path d = scene_dir("bad_size");
    const Result r = run_hlpm(d, "--frame-size 10x10");
    CHECK(r.rc == 2);
    CHECK(mentions(r.err, "--frame-size"));
  }
  {
    const fs::path d = scene_dir("bad_interval");
    const Result r = run_hlpm(d, "--frames-every 0.001");
    CHECK(r.rc == 2);
    CHECK(mentions(r.err, "sample_interval_ms"));
  }
  {
    const fs::path d = scene_dir("bad_key", "frames_every_ms = -1\n");
    const Result r = run_hlpm(d, "");
    CHECK(r.rc == 2);
    const std::string scene = kScene;
    const auto line = std::count(scene.begin(), scene.end(), '\n') + 1;
    CHECK(mentions(r.err, "scene.toml:" + std::to_string(line)));
    CHECK(mentions(r.err, "frames_every_ms"));
  }
  {
    const fs::path d = scene_dir("bad_view", "[render]\nview = \"window\"\n");
    const Result r = run_hlpm(d, "");
    CHECK(r.rc == 2);
    CHECK(mentions(r.err, "window_x_cm"));
  }
}

TEST_CASE("render: --video without ffmpeg keeps the frames and says so", "[render][cli]") {
  const fs::path d = scene_dir("no_ffmpeg");
  const Result r = run_hlpm(d, "--video --frames-every 0.05 --frame-size 320x200", "HLPM_FFMPEG=/nonexistent/ffmpeg");
  CHECK(r.rc == 0);
  CHECK(mentions(r.err, "no video"));
  CHECK(fs::exists(d / "run" / "frames" / "frame_000000.png"));
  CHECK_FALSE(fs::exists(d / "run" / "animation.mp4"));
}

TEST_CASE("render: --video assembles a browser-playable H.264 MP4 and a GIF", "[render][cli]") {
  require_ffmpeg();
  const fs::path d = scene_dir("video");
  const Result r = run_hlpm(d, "--video --frames-every 0.01 --frame-size 321x201");
  INFO(r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0));
  REQUIRE(r.rc == 0);
  REQUIRE(fs::exists(d / "run" / "animation.mp4"));
  REQUIRE(fs::exists(d / "run" / "animation.gif"));
  const std::string line = probe_stream(d / "run", "animation.mp4", "codec_name,pix_fmt", d / "probe.txt");
  CHECK(mentions(line, "h264"));
  CHECK(mentions(line, "yuv420p"));

  // Sized for a web page: the MP4 every frame at 30 fps, the GIF every second frame at 15 fps
  // (as long), each under its budget (render/video.hpp); a 321 px frame is not scaled up, only padded to even sides.
  std::size_t frames = 0;
  while (fs::exists(d / "run" / "frames" / ("frame_00000" + std::to_string(frames) + ".png")) ||
         fs::exists(d / "run" / "frames" / ("frame_0000" + std::to_string(frames) + ".png")))
    ++frames;
  REQUIRE(frames == 11);
  CHECK(probe_stream(d / "run", "animation.mp4", "width,height,r_frame_rate,nb_read_frames", d / "probe.txt") == "322,202,30/1,11");
  // GIF delays are whole centiseconds: 1/15 s is 6 or 7 of them, so its rate reads only roughly.
  CHECK(probe_stream(d / "run", "animation.gif", "width,height,nb_read_frames", d / "probe.txt") == "321,201,6");
  CHECK(fs::file_size(d / "run" / "animation.mp4") <= 5'000'000u);
  CHECK(fs::file_size(d / "run" / "animation.gif") <= 10'000'000u);
  for (const auto& e : fs::directory_iterator(d / "run")) CHECK(e.path().extension() != ".partial");
}

TEST_CASE("render: --video scales a 1080p run down to 1280 px for the MP4 and 640 px for the GIF", "[render][cli]") {
  require_ffmpeg();
  const fs::path d = scene_dir("video_1080p");
  const Result r = run_hlpm(d, "--video --frames-every 0.05 --frame-size 1920x1080");
  INFO(r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0));
  REQUIRE(r.rc == 0);
  // Frames at 0, 0.05 and 0.1 ms: three in the MP4, the first and third in the GIF.
  const std::string mp4 = probe_stream(d / "run", "animation.mp4", "width,height,nb_read_frames", d / "probe.txt");
  const std::string gif = probe_stream(d / "run", "animation.gif", "width,height,nb_read_frames", d / "probe.txt");
  CHECK(mp4 == "1280,720,3");
  CHECK(gif == "640,360,2");
}
