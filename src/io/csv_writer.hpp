#pragma once
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/archive.hpp"

namespace hlpm {

// A CSV file with a header of named columns (units in the names). Numbers are written in
// their shortest round-trip form, so equal states give equal bytes. Each row goes to the file
// in one write as it is made, so a run that is stopped leaves every finished row readable.
// A write that fails (a full disk, a file-size limit) throws an error naming the file, after
// cutting the file back to its last complete row; every later row throws too.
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
  std::uintmax_t bytes() const { return complete_; }  // the header and the complete rows
  // Checkpoints: the file's length; restored, it must be the one the writer was opened at
  // (open_run_csv reads it first).
  void transfer(Transfer& t);

 private:
  void write(const std::string& line);
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t columns_ = 0;
  std::size_t complete_ = 0;  // bytes of the header and the complete rows
  std::size_t rows_ = 0;
  bool failed_ = false;
};

// A run's CSV file: created new, or, resuming, continued from the length the checkpoint keeps
// for the writer saved as field (its transfer under that name).
CsvWriter open_run_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                       const Archive* resume, const std::string& field);

// Shortest text that reads back as the same double; "nan" for NaN.
std::string format_number(double v);

}  // namespace hlpm
