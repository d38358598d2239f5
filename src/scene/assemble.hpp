#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/body.hpp"
#include "core/crack_tracker.hpp"
#include "core/prescribed_motion.hpp"
#include "core/run_loop.hpp"
#include "core/simulation.hpp"
#include "scene/scene.hpp"

namespace hlpm {

// A material of the scene as the solver needs it, at the scene's spacing (docs/model.md 3.1,
// 3.2, 3.7).
Material material_from_spec(const MaterialSpec& spec, double spacing_cm);

// Calls f(spec, law) with the law spec of a material and the law material_from_spec made of it
// (a Spec's law is a Spec::Law): f takes each (Spec, Spec::Law) pair, so a law it lacks does
// not compile.
template <class F>
decltype(auto) visit_law(const MaterialSpec& spec, const Material& made, F&& f) {
  return std::visit(
      [&](const auto& law_spec) -> decltype(auto) {
        return f(law_spec, made.law.get<typename std::decay_t<decltype(law_spec)>::Law>());
      },
      spec.law);
}

BodyDefinition body_definition(const Scene& scene);

// Everything a run needs, built from a validated scene: only the effects the scene names
// or its materials need are created.
struct Assembly {
  std::unique_ptr<Simulation> simulation;
  std::unique_ptr<CrackTracker> tracker;
  RunControl control;
  std::vector<std::string> effect_names;
  double stable_time_step = 0;  // s, before the scene's fraction
  std::optional<LoadSetup> load;
  std::vector<std::string> material_names;  // as in the body
};

// Throws SceneError for a scene that validates key by key but cannot be built (a material
// combination the solver lacks, a lattice too large for memory, ...).
Assembly assemble(const Scene& scene);

}  // namespace hlpm
