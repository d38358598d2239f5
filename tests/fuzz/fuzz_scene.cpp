// libFuzzer target for the scene loader: any bytes either load as a valid scene or are
// rejected with a SceneError; anything else (a crash, another exception, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/body.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hlpm::Scene scene = hlpm::parse_scene(text, "fuzz.toml");
    // Build the body too when it is small: geometry the loader accepted must assemble or be
    // refused with a clear message, never crash. Small enough (about 10,000 particles) that a
    // unit stays far below the timeout with the sanitizers' and coverage's slowdown.
    if (hlpm::estimate_memory_bytes(hlpm::body_definition(scene)) < (std::size_t{2} << 20)) hlpm::assemble(scene);
  } catch (const hlpm::SceneError&) {
  }
  return 0;
}
