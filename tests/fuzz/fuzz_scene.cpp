// libFuzzer target for the scene loader: any bytes either load as a valid scene or are
// rejected with a SceneError; anything else (a crash, another exception, a hang) is a bug.
#include "fuzz_scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/body.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::fuzz {

std::optional<std::string> scene_refusal(const std::string& text) {
  try {
    const Scene scene = parse_scene(text, kSceneName);
    // Build the body too when it is small: geometry the loader accepted must assemble or be
    // refused with a clear message, never crash. Small enough (about 10,000 particles) that a
    // unit stays far below the timeout with the sanitizers' and coverage's slowdown.
    if (estimate_memory_bytes(body_definition(scene)) < (std::size_t{2} << 20)) assemble(scene);
  } catch (const SceneError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace hlpm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hlpm::fuzz::scene_refusal(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
