#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hlpm {

// A run directory that cannot be used (exists without --force, not writable).
class RunDirectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the directory a run writes into. An existing directory is never overwritten unless
// force is set; then it is removed first.
std::filesystem::path prepare_run_directory(const std::filesystem::path& dir, bool force);

// Writes a whole file so that a reader never sees half of it: a temporary file beside it,
// flushed, then renamed over the target.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// The whole file as bytes; "" when it does not exist or cannot be read (callers that compare a
// file with what it should hold treat both as "not written yet").
std::string read_text_file(const std::filesystem::path& path);

}  // namespace hlpm
