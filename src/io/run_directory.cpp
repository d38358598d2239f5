#include "io/run_directory.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace hlpm {

namespace fs = std::filesystem;

fs::path prepare_run_directory(const fs::path& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!force)
      throw RunDirectoryError(dir.string() + ": exists; a run never overwrites another without --force");
    fs::remove_all(dir, ec);
    if (ec) throw RunDirectoryError(dir.string() + ": cannot remove the previous run: " + ec.message());
  }
  fs::create_directories(dir, ec);
  if (ec) throw RunDirectoryError(dir.string() + ": cannot create the run directory: " + ec.message());
  const fs::path probe = dir / ".writable";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw RunDirectoryError(dir.string() + ": not writable: " + std::strerror(errno));
  std::fclose(f);
  fs::remove(probe, ec);
  return dir;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                  ::fsync(fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path.string() + ": write failed: " + std::strerror(ok ? errno : err));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path.string() + ": cannot rename into place: " + ec.message());
  }
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace hlpm
