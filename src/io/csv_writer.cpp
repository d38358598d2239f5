#include "io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <iterator>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace hlpm {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  try {
    write(header);
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     std::uintmax_t resume_at)
    : path_(path), columns_(columns.size()), complete_(static_cast<std::size_t>(resume_at)) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot resume: " + ec.message());
  if (size < resume_at)
    throw std::runtime_error(path.string() + ": cannot resume: " + std::to_string(size) +
                             " bytes, fewer than the checkpoint's " + std::to_string(resume_at));
  std::filesystem::resize_file(path, resume_at, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot resume: " + ec.message());
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  // The rows kept, for the message of a later failed write: every line but the header.
  std::ifstream in(path, std::ios::binary);
  const auto lines = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
  rows_ = lines > 0 ? static_cast<std::size_t>(lines - 1) : 0;
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::write(const std::string& line) {
  if (fd_ < 0) throw std::runtime_error(path_.string() + ": already closed");
  if (failed_) throw std::runtime_error(path_.string() + ": an earlier write failed");
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    // A short write leaves part of the row in the file: cut it back to the complete rows, so a
    // reader never sees a half row.
    const int err = n < 0 ? errno : ENOSPC;
    failed_ = true;
    std::string kept = "the file keeps its " + std::to_string(rows_) + " complete rows";
    if (::ftruncate(fd_, static_cast<off_t>(complete_)) != 0)
      kept = std::string("it may end in a partial row: cannot truncate: ") + std::strerror(errno);
    throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(err) + " (" + kept + ")");
  }
  complete_ += line.size();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw std::logic_error(path_.string() + ": row width does not match the header");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    // A value that does not exist (no crack tip yet) is an empty cell, as CSV readers expect.
    if (!std::isnan(values[i])) line += format_number(values[i]);
  }
  line += '\n';
  write(line);
  ++rows_;
}

void CsvWriter::close() {
  if (fd_ < 0) return;
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) throw std::runtime_error(path_.string() + ": close failed: " + std::strerror(errno));
}

void CsvWriter::transfer(Transfer& t) {
  std::size_t bytes = complete_;
  t("bytes", bytes);
  if (t.restoring() && bytes != complete_)
    throw Archive::Mismatch("checkpoint: " + path_.string() + " was continued from " + std::to_string(complete_) +
                            " bytes, the checkpoint holds " + std::to_string(bytes));
}

CsvWriter open_run_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                       const Archive* resume, const std::string& field) {
  if (!resume) return CsvWriter(path, columns);
  std::size_t bytes = 0;
  Transfer::restore_from(*resume, field + "/")("bytes", bytes);
  return CsvWriter(path, columns, static_cast<std::uintmax_t>(bytes));
}

}  // namespace hlpm
