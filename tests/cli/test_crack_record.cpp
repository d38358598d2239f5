// The crack record of the predefined plates against their own break records: the tip that
// crack_tip.csv (and so the frames) report follows the crack through the damaged particles,
// checked by tests/cli/check_crack_record.py from snapshots.h5 without hlpm's tracker.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

TEST_CASE("the plates' crack tip follows the crack connected to the notch", "[cli][crack]") {
  TempDir tmp("crack-record");
  for (const char* plate : {"notched_plate_ductile", "notched_plate_intermediate", "notched_plate_brittle"}) {
    INFO(plate);
    const fs::path dir = tmp.path / plate;
    const std::string scene = source_dir() + "/experiments/" + plate + ".toml";
    REQUIRE(run_shell(hlpm_binary() + " run " + scene + " --out " + dir.string() + " --quiet --threads 1") == 0);
    const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
    CHECK(s["crack_join"] == "loose_chain");
    // Every plate's crack runs through before the scene's end, and the record says so.
    CHECK(s["cut_through_time_ms"].is_number());
    const std::string check = "/usr/bin/python3 '" + source_dir() + "/tests/cli/check_crack_record.py' '" +
                              dir.string() + "' --tolerance-r0 2 --force-drop-ms 0.1";
    CHECK(run_shell(check) == 0);
  }
}
