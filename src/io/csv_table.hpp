#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hlpm {

// A CSV file hlpm wrote (or one like it), read whole and addressed by its header's column
// names, never by position, so that a column added to a file breaks no reader.
struct CsvTable {
  std::string path;  // of the file read, for errors
  std::vector<std::string> header;
  std::vector<std::vector<std::optional<double>>> rows;  // an empty cell is nullopt

  // The index of the named column, -1 when there is none.
  int column(const std::string& name) const;
  // The same, throwing CsvError naming the file and the column when there is none.
  std::size_t require_column(const std::string& name) const;
};

// A file that is missing, empty, or holds a row with another count of cells than the header or
// a cell that is not a number. what() names the file and the line.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Lines end in LF, or CRLF as spreadsheets and Python's csv module write (RFC 4180); blank
// lines are skipped; "nan" and "inf" are numbers.
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace hlpm
