#include "render/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "render/frame.hpp"

namespace hlpm::render {

void write_file_atomically(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size,
                           const char* what) {
  const std::filesystem::path partial = path.string() + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (!file) throw RenderError(partial.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(data, 1, size, file) == size;
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const std::string why = std::strerror(written ? errno : write_errno);
    std::remove(partial.c_str());
    throw RenderError(path.string() + ": writing " + what + " failed: " + why);
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::remove(partial.c_str());
    throw RenderError(path.string() + ": " + ec.message());
  }
}

}  // namespace hlpm::render
