// Each bad input gets its message and exit code 2, and leaves no output directory behind.
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

const std::string kPlate = read_file(source_dir() + "/tests/data/small_plate.toml");

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kPlate;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("bad scenes exit 2 with FILE:LINE: key: value: allowed, and create nothing", "[cli][bad_input]") {
  struct Case {
    const char* from;
    const char* to;
    const char* key;
  };
  const Case cases[] = {
      {"step_fraction", "step_fractoin", "time.step_fractoin"},
      {"q = 14", "q = 7", "material[0].q"},
      {"p = 7", "p = 0", "material[0].p"},
      {"spacing_cm = 0.2", "spacing_cm = 0", "lattice.spacing_cm"},
      {"youngs_modulus_GPa = 150.706", "youngs_modulus_GPa = -3", "material[0].youngs_modulus_GPa"},
      {"density_g_cm3 = 2.0", "density_g_cm3 = 0", "material[0].density_g_cm3"},
      {"step_fraction = 0.9", "step_fraction = 1.01", "time.step_fraction"},
      {"density_g_cm3 = 2.0", "density_g_cm3 = 2.0\npoisson_ratio = 0.45", "material[0].poisson_ratio"},
      {"x_cm = [0.0, 0.8]", "x_cm = [0.0, 13.0]", "notch[0].x_cm"},
      {"end_ms = 2.5", "end_ms = \"long\"", "time.end_ms"},
      {"[[grip]]", "[[grip]\n", "(syntax)"},
  };
  TempDir tmp("bad");
  for (const Case& c : cases) {
    const fs::path scene = tmp.path / "bad.toml";
    const fs::path out = tmp.path / "out";
    const fs::path err = tmp.path / "err.txt";
    write_file(scene, replaced(c.from, c.to));
    const int rc = run_shell(hlpm_binary() + " run " + scene.string() + " --out " + out.string() + " 2> " +
                             err.string());
    const std::string msg = read_file(err);
    INFO(c.key << ": " << msg);
    CHECK(rc == 2);
    CHECK(msg.rfind(scene.string() + ":", 0) == 0);
    CHECK(msg.find(std::string(": ") + c.key + ": ") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("an unreadable scene and an unwritable directory exit 2", "[cli][bad_input]") {
  TempDir tmp("unwritable");
  CHECK(run_shell(hlpm_binary() + " run " + (tmp.path / "missing.toml").string() + " --quiet 2>/dev/null") == 2);
  const fs::path locked = tmp.path / "locked";
  fs::create_directories(locked);
  write_file(tmp.path / "file", "x");
  // A path under a regular file can never be created, whoever runs the test.
  CHECK(run_shell(hlpm_binary() + " run " + source_dir() + "/tests/data/small_plate.toml --out " +
                  (tmp.path / "file" / "run").string() + " --quiet 2>/dev/null") == 2);
}
