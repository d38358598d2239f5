// hlpm render: a snapshot drawn again is the run's own frame, before a main crack too.
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

TEST_CASE("hlpm render of a snapshot before the main crack draws the run's frame: no tip, 'no main crack'", "[render]") {
  TempDir tmp("render_before_crack");
  // The CI beam has no notch: its main crack starts at about 2.1 ms; its frame at 1.5 ms has none.
  std::string scene = read_file(fs::path(source_dir()) / "experiments" / "ci" / "ci_beam_bare.toml");
  const std::string end = "end_ms = 3.0";
  REQUIRE(scene.find(end) != std::string::npos);
  scene.replace(scene.find(end), end.size(), "end_ms = 1.6");
  write_file(tmp.path / "beam.toml", scene);
  const fs::path run = tmp.path / "run";
  const std::string hlpm = "'" + hlpm_binary() + "'";
  REQUIRE(run_shell(hlpm + " run " + (tmp.path / "beam.toml").string() + " --out " + run.string() +
                    " --quiet --snapshots-every 1.5") == 0);
  REQUIRE(fs::exists(run / "frames" / "frame_000001.png"));
  const fs::path png = tmp.path / "at1.5ms.png";
  REQUIRE(run_shell(hlpm + " render " + run.string() + " --time 1.5 --out " + png.string() + " 2>/dev/null") == 0);
  CHECK(read_file(png) == read_file(run / "frames" / "frame_000001.png"));
  // Without crack_tip.csv there is no crack to draw: refused, as without snapshots.
  fs::remove(run / "crack_tip.csv");
  CHECK(run_shell(hlpm + " render " + run.string() + " --time 1.5 --out " + png.string() + " --force 2>/dev/null") == 2);
}
