// hlpm compare, through the binary: the CI variants against tests/reference/, and each kind of
// change it must catch.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "render/png_io.hpp"
#include "compare_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace hlpm::test;

namespace {

fs::path copy_reference(const TempDir& tmp, const std::string& variant) {
  const fs::path dst = tmp.path / "copy";
  fs::copy(reference(variant), dst, fs::copy_options::recursive);
  return dst;
}

}  // namespace

TEST_CASE("each CI variant reproduces its reference for 1 and 2 threads", "[compare]") {
  for (const std::string variant :
       {"ci_plate_brittle", "ci_plate_ductile", "ci_beam_bare", "ci_branching_glass", "ci_kalthoff_winkler"}) {
    INFO(variant);
    TempDir tmp("cmp-" + variant);
    const std::string scene = source_dir() + "/experiments/ci/" + variant + ".toml";
    // The variants have 1,281 to 5,865 points: two threads split them only when forced to.
    const int threads = variant == "ci_plate_brittle" ? 1 : 2;
    REQUIRE(run_shell((threads > 1 ? split_threads() : std::string()) + hlpm_binary() + " run " + scene + " --quiet --threads " + std::to_string(threads) +
                      " --out " + (tmp.path / "run").string()) == 0);
    // The loops ran on the thread count asked for: split, not on one thread below the threshold.
    CHECK(read_file(tmp.path / "run/summary.json").find("\"threads\": " + std::to_string(threads) + ",") !=
          std::string::npos);
    CHECK(compare(tmp.path / "run", reference(variant), tmp.path) == 0);
    INFO(read_file(tmp.path / "stdout") + read_file(tmp.path / "stderr"));
    CHECK(fs::exists(tmp.path / "report/report.md"));
    CHECK(fs::exists(tmp.path / "report/report.json"));
    if (variant == "ci_plate_brittle") {
      REQUIRE(run_shell(split_threads() + hlpm_binary() + " run " + scene + " --quiet --threads 2 --out " +
                        (tmp.path / "run2").string()) == 0);
      CHECK(compare(tmp.path / "run", tmp.path / "run2", tmp.path) == 0);
      // Not merely within tolerance: the same bytes.
      for (const char* f : {"crack_tip.csv", "energy.csv", "frames/frame_000001.png"})
        CHECK(read_file(tmp.path / "run" / f) == read_file(tmp.path / "run2" / f));
      CHECK(read_file(tmp.path / "run2/summary.json").find("\"threads\": 2,") != std::string::npos);
    }
  }
}

TEST_CASE("a perturbed patch of pixels fails with a diff image", "[compare]") {
  TempDir tmp("cmp-pixels");
  const fs::path run = copy_reference(tmp, "ci_plate_brittle");
  const fs::path frame = run / "frames/frame_000001.png";
  hlpm::render::Image img = hlpm::render::read_png(frame);
  for (int y = 100; y < 130; ++y)
    for (int x = 200; x < 230; ++x) img.pixel(x, y)[0] = static_cast<std::uint8_t>(255 - img.pixel(x, y)[0]);
  hlpm::render::write_png(frame, img);
  CHECK(compare(run, reference("ci_plate_brittle"), tmp.path) == 1);
  const std::string out = read_file(tmp.path / "stdout");
  CHECK(out.find("frames/frame_000001.png") != std::string::npos);
  CHECK(out.find("frame_000000") == std::string::npos);
  CHECK(fs::exists(tmp.path / "report/diff_frame_000001.png"));
  CHECK(read_file(tmp.path / "report/report.md").find("frame_000001") != std::string::npos);
}

TEST_CASE("a crack tip shifted by one lattice spacing fails", "[compare]") {
  TempDir tmp("cmp-tip");
  const fs::path run = copy_reference(tmp, "ci_plate_brittle");
  std::istringstream in(read_file(run / "crack_tip.csv"));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  bool shifted = false;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (b > a + 1) {  // a tip: x += r0 = 0.2 cm
      line = line.substr(0, a + 1) + std::to_string(std::stod(line.substr(a + 1, b - a - 1)) + 0.2) + line.substr(b);
      shifted = true;
    }
    out += line + "\n";
  }
  REQUIRE(shifted);
  write_file(run / "crack_tip.csv", out);
  CHECK(compare(run, reference("ci_plate_brittle"), tmp.path) == 1);
  CHECK(read_file(tmp.path / "stdout").find("crack_tip.csv: tip moved by 0.2") != std::string::npos);
}

TEST_CASE("a metric past its tolerance fails and a tolerance file can allow it", "[compare]") {
  TempDir tmp("cmp-metric");
  const fs::path run = copy_reference(tmp, "ci_plate_brittle");
  std::string s = read_file(run / "summary.json");
  const auto at = s.find("\"broken_bonds\": ");
  REQUIRE(at != std::string::npos);
  s.insert(at + 16, "50");  // 183 -> 50183
  write_file(run / "summary.json", s);
  CHECK(compare(run, reference("ci_plate_brittle"), tmp.path) == 1);
  CHECK(read_file(tmp.path / "stdout").find("summary.json broken_bonds") != std::string::npos);
  write_file(tmp.path / "tol.toml", "[metrics.broken_bonds]\nabs = 100000\n");
  CHECK(compare(run, reference("ci_plate_brittle"), tmp.path, "--tolerances " + (tmp.path / "tol.toml").string()) ==
        0);
}

TEST_CASE("a reference from before summary.json had precision reads as double", "[compare][precision]") {
  TempDir tmp("cmp-precision");
  const fs::path old_ref = copy_reference(tmp, "ci_plate_brittle");
  std::string s = read_file(old_ref / "summary.json");
  const std::string key = "  \"precision\": \"double\",\n";
  const auto at = s.find(key);
  REQUIRE(at != std::string::npos);
  write_file(old_ref / "summary.json", s.substr(0, at) + s.substr(at + key.size()));
  CHECK(compare(reference("ci_plate_brittle"), old_ref, tmp.path) == 0);
  // A single-precision run against a double reference is another run, and says so.
  std::string single = s;
  single.replace(at, key.size(), "  \"precision\": \"single\",\n");
  write_file(old_ref / "summary.json", single);
  CHECK(compare(reference("ci_plate_brittle"), old_ref, tmp.path) == 1);
  CHECK(read_file(tmp.path / "stdout").find("summary.json precision") != std::string::npos);
}

TEST_CASE("a missing frame is a mismatched run: exit 2 naming it", "[compare]") {
  TempDir tmp("cmp-frame");
  const fs::path run = copy_reference(tmp, "ci_plate_brittle");
  fs::remove(run / "frames/frame_000002.png");
  CHECK(compare(run, reference("ci_plate_brittle"), tmp.path) == 2);
  CHECK(read_file(tmp.path / "stderr").find("frame_000002.png (missing in the run)") != std::string::npos);
}

TEST_CASE("bad input: exit 2 and a message", "[compare]") {
  TempDir tmp("cmp-bad");
  CHECK(compare(tmp.path / "nothing", reference("ci_beam_bare"), tmp.path) == 2);
  CHECK(read_file(tmp.path / "stderr").find("not a run directory") != std::string::npos);
  CHECK(compare(reference("ci_plate_brittle"), reference("ci_beam_bare"), tmp.path) == 2);
  CHECK(read_file(tmp.path / "stderr").find("different scenes") != std::string::npos);
  write_file(tmp.path / "tol.toml", "[frames]\npixel_treshold = 3\n");
  CHECK(compare(reference("ci_beam_bare"), reference("ci_beam_bare"), tmp.path,
                "--tolerances " + (tmp.path / "tol.toml").string()) == 2);
  CHECK(read_file(tmp.path / "stderr").find("pixel_treshold: unknown key") != std::string::npos);
  const fs::path run = copy_reference(tmp, "ci_beam_bare");
  fs::remove(run / "summary.json");
  CHECK(compare(run, reference("ci_beam_bare"), tmp.path) == 2);
  CHECK(read_file(tmp.path / "stderr").find("summary.json: missing") != std::string::npos);
}

TEST_CASE("CSVs with CRLF line endings compare as the same CSVs", "[compare]") {
  // RFC 4180's line ending, which spreadsheets and Python's csv module write.
  TempDir tmp("cmp-crlf");
  const fs::path run = copy_reference(tmp, "ci_beam_bare");
  for (const char* name : {"crack_tip.csv", "load_displacement.csv"}) {
    std::string text = read_file(run / name), crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    REQUIRE(crlf.size() > text.size());
    write_file(run / name, crlf);
  }
  CHECK(compare(run, reference("ci_beam_bare"), tmp.path) == 0);
  INFO(read_file(tmp.path / "stdout") + read_file(tmp.path / "stderr"));
  CHECK(read_file(tmp.path / "stderr").find("not a number") == std::string::npos);
}
