#include "io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

#include "io/h5.hpp"

namespace hlpm {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "hlpm checkpoint";
// 2: each part's fields under its own names (Transfer); version 1 packed several fields into
// one array by position and is refused.
constexpr std::int64_t kVersion = 2;

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The archive type of a dataset, from its HDF5 type.
Archive::Array read_array(const h5::File& f, const std::string& name) {
  h5::Handle set(f.check(H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT), "open " + name));
  h5::Handle type(H5Dget_type(set));
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT) return f.read<double>(name);
  if (cls == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
    if (size == 8 && is_signed) return f.read<std::int64_t>(name);
    if (size == 4 && is_signed) return f.read<std::int32_t>(name);
    if (size == 4) return f.read<std::uint32_t>(name);
    if (size == 1 && !is_signed) return f.read<std::uint8_t>(name);
  }
  throw h5::Error(f.path().string() + ": " + name + ": a type no checkpoint writes");
}

}  // namespace

std::string scene_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_checkpoint(const fs::path& path, const Archive& archive, const CheckpointHeader& header) {
  const fs::path tmp = path.string() + ".tmp";
  try {
    h5::File f(tmp, h5::File::Mode::Create);
    f.attribute("/", "format", std::string(kFormat));
    f.attribute("/", "version", kVersion);
    f.attribute("/", "scene_hash", header.scene_hash);
    f.attribute("/", "scene_path", header.scene_path);
    f.attribute("/", "options", header.options_json);
    f.attribute("/", "time_s", header.time);
    f.attribute("/", "step", header.step);
    for (const auto& [name, array] : archive.arrays()) {
      const std::string dataset = "archive/" + name;
      std::visit([&](const auto& v) { f.write(dataset, v); }, array);
    }
    f.close();
    sync_file(tmp);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

Archive read_checkpoint(const fs::path& path, CheckpointHeader& header) {
  h5::File f(path, h5::File::Mode::ReadOnly);
  if (!f.has_attribute("/", "format") || f.string_attribute("/", "format") != kFormat)
    throw h5::Error(path.string() + ": not an hlpm checkpoint");
  if (f.int_attribute("/", "version") != kVersion)
    throw h5::Error(path.string() + ": checkpoint version " + std::to_string(f.int_attribute("/", "version")) +
                    ", this hlpm reads version " + std::to_string(kVersion) +
                    ": resume it with the hlpm that wrote it, or run the scene again");
  header.scene_hash = f.string_attribute("/", "scene_hash");
  header.scene_path = f.string_attribute("/", "scene_path");
  header.options_json = f.string_attribute("/", "options");
  header.time = f.double_attribute("/", "time_s");
  header.step = f.int_attribute("/", "step");
  Archive a;
  const std::string prefix = "archive/";
  for (const std::string& name : f.datasets())
    if (name.rfind(prefix, 0) == 0) a.set(name.substr(prefix.size()), read_array(f, name));
  return a;
}

}  // namespace hlpm
