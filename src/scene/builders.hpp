#pragma once
// The builders assemble() composes: one function per feature of a scene, each building its
// feature from the scene's tables and the body in one call (as Box2D builds each body, shape
// or joint from its definition) and returning all that the feature adds to the run as one
// value. A new feature is a new builder and one line in assemble() (docs/developing.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/body.hpp"
#include "core/crack_tracker.hpp"
#include "core/effect.hpp"
#include "core/prescribed_motion.hpp"
#include "core/run_loop.hpp"
#include "scene/scene.hpp"

namespace hlpm {

// What one feature adds to a run: its effects, each with the particles it acts on alone, and
// its prescribed motions, in the order the run takes them.
struct Parts {
  std::vector<PlacedEffect> effects;
  std::vector<PrescribedMotion> motions;
};

// The body of the scene's lattice, regions and notches; throws SceneError for one too large
// for memory or without particles.
Body build_scene_body(const Scene& scene);

// Axial bonds grouped by the materials they join, one effect per group (docs/model.md 3.1,
// 3.4); a material's own bonds act on its particles alone, interface bonds span two.
Parts build_bonds(const Scene& scene, const Body& body);
// The angular springs of each material that has them (docs/model.md 3.3).
Parts build_angular_springs(const Scene& scene, const Body& body);
// Contact between particles that lost their bond (docs/model.md 3.5), when [contact] asks.
Parts build_contact(const Scene& scene, const Body& body);
// The rigid striker with mass (docs/model.md 4.1), when [indenter] places one; throws
// SceneError when it starts overlapping the body.
Parts build_indenter(const Scene& scene, const Body& body);
// Mass-proportional damping, when [damping] sets a coefficient.
Parts build_damping(const Scene& scene);

// [[grip]]: an edge's particles at a fixed velocity, one motion each.
struct Grips {
  Parts parts;
  std::optional<std::size_t> top, bottom;  // the top and bottom edges' grips, in parts.motions
};
Grips build_grips(const Scene& scene, const Body& body);

// [[support]] (docs/model.md 4): a "hold" patch is a motion; rollers and platens are rigid
// tools, one RigidTools effect for all. Each support has a point whose deflection the load's
// readout subtracts: its centre in x, holds first, then tools, each in the scene's order.
struct Supports {
  Parts parts;
  std::vector<std::size_t> holds;  // the hold patches' motions, in parts.motions
  std::vector<double> centres_x;   // cm
};
Supports build_supports(const Scene& scene, const Body& body);

// [load] (docs/model.md 4): the patch's motion and its readout (LoadSetup), whose motion
// indices the caller sets once it knows where the motions go.
struct Load {
  Parts parts;
  LoadSetup setup;
};
std::optional<Load> build_load(const Scene& scene, const Body& body, const Supports& supports);

// [[traction]] (docs/model.md 4): one dead-load effect per traction, on its edge's patch.
Parts build_tractions(const Scene& scene, const Body& body);

// Choice (docs/model.md 4): with [initial] velocity_profile, the interior starts with the
// linear velocity profile between the top and the bottom grip (indices in sim.motions()).
void set_initial_velocities(const Scene& scene, Simulation& sim, std::optional<std::size_t> top_grip,
                            std::optional<std::size_t> bottom_grip);

// The time step ([time]: its fraction of the stable one, s) and its compression guard.
SimulationOptions build_step_options(const Scene& scene, double stable_time_step);
// When the run samples and stops ([time], [output], [crack], [stop]).
RunControl build_control(const Scene& scene);
// The crack tracker, following the main crack from its mouth along its direction ([crack],
// default: the first notch's).
std::unique_ptr<CrackTracker> build_tracker(const Scene& scene, const Body& body);

}  // namespace hlpm
