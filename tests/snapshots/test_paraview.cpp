// ParaView as a client of snapshots.xdmf: ParaView's own XDMF readers, run by pvpython without a
// display, must see the time steps, the particle block with its point arrays and the bond block
// that snapshots.h5 holds (tests/snapshots/paraview_check.py compares them with h5py).
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

std::string paraview_check() { return "'" + source_dir() + "/tests/snapshots/paraview_check.py'"; }

// pvpython comes with Debian's python3-paraview, which scripts/install-deps.sh installs: a
// missing one is an installation fault, reported as such rather than skipped.
void require_pvpython() {
  if (run_shell("command -v pvpython > /dev/null 2>&1") != 0)
    FAIL("pvpython not found on PATH: install Debian's python3-paraview (scripts/install-deps.sh installs it)");
}

}  // namespace

TEST_CASE("ParaView reads snapshots.xdmf as snapshots.h5 holds it", "[snapshots][paraview]") {
  require_pvpython();
  TempDir tmp("paraview");
  const fs::path run = tmp.path / "run";
  REQUIRE(run_shell("'" + hlpm_binary() + "' run '" + source_dir() + "/experiments/ci/ci_plate_brittle.toml' --out " +
                    run.string() + " --quiet --snapshots-every 0.25") == 0);
  // The 12 cm CI plate: 61 columns by 21 rows; snapshots at 0, 0.25, ..., 2.5 ms.
  const std::string expect = " --snapshots 11 --particles 1281";
  for (const std::string reader : {"Xdmf3ReaderT", "XDMFReader"}) {
    INFO(reader);
    CHECK(run_shell("pvpython " + paraview_check() + " '" + run.string() + "' --reader " + reader + expect) == 0);
  }

  // The check fails when ParaView would show a snapshot another snapshot's positions, or a count
  // other than the one expected.
  const fs::path bad = tmp.path / "bad";
  fs::create_directories(bad);
  fs::copy_file(run / "snapshots.h5", bad / "snapshots.h5");
  std::string xdmf = read_file(run / "snapshots.xdmf");
  const std::string from = "particles_3/position<";
  const auto at = xdmf.find(from);
  REQUIRE(at != std::string::npos);
  write_file(bad / "snapshots.xdmf", xdmf.replace(at, from.size(), "particles_2/position<"));
  CHECK(run_shell("pvpython " + paraview_check() + " '" + bad.string() + "' > /dev/null 2>&1") == 1);
  CHECK(run_shell("pvpython " + paraview_check() + " '" + run.string() + "' --snapshots 10 > /dev/null 2>&1") == 1);
}
