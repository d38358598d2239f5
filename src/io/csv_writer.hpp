#pragma once
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace hlpm {

// A CSV file with a header of named columns (units in the names). Numbers are written in
// their shortest round-trip form, so equal states give equal bytes. Each row is flushed,
// so a run that is stopped leaves every finished row readable.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  // Continues a file a stopped run wrote: cut back to its first resume_at bytes (the rows the
  // checkpoint covers) and appended to.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns, std::uintmax_t resume_at);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);
  void close();
  const std::filesystem::path& path() const { return path_; }
  std::uintmax_t bytes() const { return bytes_; }  // written so far, all flushed

 private:
  void write(const std::string& line);
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::uintmax_t bytes_ = 0;
};

// Shortest text that reads back as the same double; "nan" for NaN.
std::string format_number(double v);

}  // namespace hlpm
