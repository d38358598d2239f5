// The builders assemble() composes: each returns its feature's effects with the particle sets
// they act on, and its motions, as one value.
#include <catch2/catch.hpp>

#include "core/rigid_tools.hpp"
#include "scene/assemble.hpp"
#include "scene/builders.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

std::string experiment(const std::string& path) { return read_file(fs::path(source_dir()) / "experiments" / path); }

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The CI beam on a hold patch at its left end, its right roller, and a platen under mid-span.
Scene beam_on_three_supports() {
  std::string t = experiment("ci/ci_beam_bare.toml");
  t = replace(t, "kind = \"roller\"\ncenter_x_cm = 0.1\nradius_cm = 0.2", "kind = \"hold\"\nx_cm = [0.0, 0.25]");
  t = replace(t, "[load]", "[[support]]\nedge = \"bottom\"\nkind = \"platen\"\nx_cm = [6.0, 6.6]\n\n[load]");
  return parse_scene(t, "beam.toml");
}

}  // namespace

TEST_CASE("builders: a material's own bonds act on its particles, interface bonds span two", "[builders]") {
  const Scene scene = parse_scene(experiment("beam_retrofit_top.toml"), "beam_retrofit_top.toml");
  const Body body = build_scene_body(scene);
  const Parts bonds = build_bonds(scene, body);
  REQUIRE(bonds.effects.size() == 3);
  CHECK(bonds.motions.empty());
  CHECK(bonds.effects[0].effect->name() == "linear_bonds(beam)");
  CHECK(bonds.effects[0].particle_set == 0);
  CHECK(bonds.effects[1].effect->name() == "interface_bonds(beam|layer)");
  CHECK(bonds.effects[1].particle_set == kSpansParticleSets);
  CHECK(bonds.effects[2].particle_set == 1);
  // No material of this scene has angular springs (nu = 1/3), and contact is off.
  CHECK(build_angular_springs(scene, body).effects.empty());
}

TEST_CASE("builders: supports are hold motions and one rigid-tools effect, each with the centre the load reads", "[builders]") {
  const Scene scene = beam_on_three_supports();
  const Body body = build_scene_body(scene);
  const Supports supports = build_supports(scene, body);
  REQUIRE(supports.parts.motions.size() == 1);
  CHECK(supports.parts.motions[0].name() == "support_bottom_0");
  CHECK(supports.holds == std::vector<std::size_t>{0});
  REQUIRE(supports.parts.effects.size() == 1);
  const auto* tools = dynamic_cast<const RigidTools*>(supports.parts.effects[0].effect.get());
  REQUIRE(tools);
  CHECK(supports.parts.effects[0].particle_set == kSpansParticleSets);
  REQUIRE(tools->tools().size() == 2);
  CHECK(tools->tools()[0].name == "support_bottom_1");
  CHECK(tools->tools()[1].name == "support_bottom_2");
  // Holds first (the mean x of the patch's particles: 0, 0.1, 0.2 cm), then the tools in order.
  REQUIRE(supports.centres_x.size() == 3);
  CHECK(supports.centres_x[0] == Approx(0.1));
  CHECK(supports.centres_x[1] == 12.6);
  CHECK(supports.centres_x[2] == Approx(6.3));

  // The load reads its deflection against the bottom particles over those centres, and the
  // assembled run points it at the hold's motion among all motions (after the grips: none).
  const std::optional<Load> load = build_load(scene, body, supports);
  REQUIRE(load);
  REQUIRE(load->setup.support_particles.size() == 3);
  CHECK(body.lattice.position(load->setup.support_particles[1])[0] == Approx(12.6).margin(0.05));
  const Assembly a = assemble(scene);
  REQUIRE(a.load);
  CHECK(a.load->support_motions == std::vector<std::size_t>{0});
  CHECK(a.simulation->motions()[a.load->motion].name() == "load");
  CHECK(a.load->support_particles == load->setup.support_particles);
}

TEST_CASE("builders: damping is one more effect spanning every set, and off without a coefficient", "[builders]") {
  Scene scene = parse_scene(experiment("ci/ci_plate_brittle.toml"), "plate.toml");
  CHECK(build_damping(scene).effects.empty());
  scene.damping.coefficient_per_s = 100;
  const Parts damping = build_damping(scene);
  REQUIRE(damping.effects.size() == 1);
  CHECK(damping.effects[0].effect->name() == "damping");
  CHECK(damping.effects[0].particle_set == kSpansParticleSets);
  const Assembly a = assemble(scene);
  CHECK(a.effect_names.back() == "prescribed_motion(grip_bottom)");
  CHECK(std::find(a.effect_names.begin(), a.effect_names.end(), "damping") != a.effect_names.end());
}
