// One CSV reader for every reader of hlpm's CSV files: columns by their header's names.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/csv_table.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

TEST_CASE("csv table: columns by name, empty cells as none, CRLF lines, nan", "[csv]") {
  TempDir tmp("csv_table");
  const auto file = tmp.path / "crack_tip.csv";
  write_file(file, "time_ms,tip_x_cm,broken_bonds\r\n0,,0\r\n\r\n0.5,1.25,nan\r\n");
  const CsvTable t = read_csv(file);
  REQUIRE(t.rows.size() == 2);
  CHECK(t.column("tip_x_cm") == 1);
  CHECK(t.column("tip_y_cm") == -1);
  CHECK_THROWS_WITH(t.require_column("tip_y_cm"), Catch::Contains("crack_tip.csv: no column tip_y_cm"));
  const std::size_t tip = t.require_column("tip_x_cm");
  CHECK_FALSE(t.rows[0][tip]);
  CHECK(t.rows[1][tip] == 1.25);
  CHECK(std::isnan(*t.rows[1][t.require_column("broken_bonds")]));
}

TEST_CASE("csv table: a short row, a word and a missing file are errors naming file and line", "[csv]") {
  TempDir tmp("csv_bad");
  const auto file = tmp.path / "a.csv";
  write_file(file, "a,b\n1,2\n3\n");
  CHECK_THROWS_WITH(read_csv(file), Catch::Contains("a.csv:3: 1 cells, the header has 2"));
  write_file(file, "a,b\n1,two\n");
  CHECK_THROWS_WITH(read_csv(file), Catch::Contains("a.csv:2: not a number: two"));
  write_file(file, "");
  CHECK_THROWS_WITH(read_csv(file), Catch::Contains("a.csv: empty"));
  CHECK_THROWS_AS(read_csv(tmp.path / "none.csv"), CsvError);
}
