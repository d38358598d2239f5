#pragma once
// The scene loader's fuzz target, as a function the corpus replay can ask for the outcome.
#include <optional>
#include <string>

namespace hlpm::fuzz {

// The file name the loader is given, so the first field of every refusal reads
// "fuzz.toml:LINE: key: ...".
inline constexpr const char* kSceneName = "fuzz.toml";

// What the loader makes of the bytes: nothing when they load (and, for a small body,
// assemble), or the message of the SceneError that refuses them. Any other exception escapes.
std::optional<std::string> scene_refusal(const std::string& text);

}  // namespace hlpm::fuzz
