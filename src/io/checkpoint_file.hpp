#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/archive.hpp"

namespace hlpm {

// What a checkpoint says about the run besides its state: enough to refuse a resume that
// would not continue the same run.
struct CheckpointHeader {
  std::string scene_hash;    // of the scene text (scene_hash())
  std::string scene_path;    // the scene file the run was started from
  std::string options_json;  // the command line's run options that shape the outputs
  double time = 0;           // s
  std::int64_t step = 0;
};

// DIR/checkpoint.h5: the archive under /archive, the header as attributes of the root.
// Written to a temporary file beside it, flushed to the disk, then renamed over the old one,
// so a reader finds the previous checkpoint or the new one, never half of one.
void write_checkpoint(const std::filesystem::path& path, const Archive& archive, const CheckpointHeader& header);
Archive read_checkpoint(const std::filesystem::path& path, CheckpointHeader& header);

// FNV-1a 64 of the text, as 16 hex digits: tells an edited scene from the one a run used.
std::string scene_hash(const std::string& text);

}  // namespace hlpm
