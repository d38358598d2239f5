#include "io/csv_writer.hpp"

#include <cerrno>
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
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  write(header);
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     std::uintmax_t resume_at)
    : path_(path), columns_(columns.size()), bytes_(resume_at) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot resume: " + ec.message());
  if (size < resume_at)
    throw std::runtime_error(path.string() + ": cannot resume: " + std::to_string(size) +
                             " bytes, fewer than the checkpoint's " + std::to_string(resume_at));
  std::filesystem::resize_file(path, resume_at, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot resume: " + ec.message());
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::write(const std::string& line) {
  if (!file_) throw std::runtime_error(path_.string() + ": already closed");
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(errno));
  bytes_ += line.size();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw std::logic_error(path_.string() + ": row width does not match the header");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += format_number(values[i]);
  }
  line += '\n';
  write(line);
}

void CsvWriter::close() {
  if (!file_) return;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw std::runtime_error(path_.string() + ": close failed: " + std::strerror(errno));
}

}  // namespace hlpm
