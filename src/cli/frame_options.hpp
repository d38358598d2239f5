#pragma once
#include <filesystem>
#include <optional>

#include "cli/commands.hpp"
#include "render/frame_recorder.hpp"
#include "scene/assemble.hpp"
#include "scene/scene.hpp"

namespace hlpm::cli {

// What frames a run writes, from its scene and command line; nothing when neither asks for
// frames. Throws std::invalid_argument for a command-line value the scene cannot take.
std::optional<render::FrameOptions> frame_options(const Scene& scene, const RunOptions& options,
                                                  const std::filesystem::path& run_dir, const Assembly& assembly);

}  // namespace hlpm::cli
