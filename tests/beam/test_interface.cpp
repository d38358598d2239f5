#include <catch2/catch.hpp>

#include "beam_scenes.hpp"
#include "core/axial_bonds.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

using namespace hlpm;

namespace {

const AxialBonds* find_group(const Simulation& sim, const std::string& name) {
  for (const auto& e : sim.effects())
    if (e->name() == name) return dynamic_cast<const AxialBonds*>(e.get());
  return nullptr;
}

}  // namespace

TEST_CASE("beam: interface bonds: two half-bonds in series, the smaller failure strain (docs/model.md 3.4)", "[beam][interface]") {
  const Scene scene = parse_scene(beam_test::small_beam(true, false), "small.toml");
  const Assembly a = assemble(scene);
  const Material& beam = a.simulation->body().materials[0];
  const Material& layer = a.simulation->body().materials[1];
  const AxialBonds* iface = find_group(*a.simulation, "interface_bonds(beam|layer)");
  REQUIRE(iface);
  REQUIRE(iface->bond_count() > 0);
  const double sa = beam.law.stiffness_at_rest(), sb = layer.law.stiffness_at_rest();
  REQUIRE(sa == Approx(3.0e10 * 0.1));
  REQUIRE(sb == Approx(15.457e10 * 0.1));
  const auto* law = iface->law().get_if<LinearBrittleLaw>();
  REQUIRE(law);
  CHECK(law->S0 == Approx(2 * sa * sb / (sa + sb)));
  // The beam fails at 60 MPa / 3 GPa = 2% strain, the layer necks at 1.29 r0: 2% wins.
  CHECK(law->rt == Approx(0.1 * 1.02));
  CHECK(layer.law.failure_strain() == Approx(std::pow(5.0 / 3.0, 0.5) - 1.0));
  CHECK(law->rc == 0.0);
}

TEST_CASE("beam: interface bonds: a scene can set stiffness and failure strain explicitly", "[beam][interface]") {
  const Scene scene = parse_scene(
      beam_test::small_beam(true, false, "[interface]\nstiffness_dyn_per_cm = 1.0e9\nfailure_strain = 0.005\n"),
      "small.toml");
  const Assembly a = assemble(scene);
  const AxialBonds* iface = find_group(*a.simulation, "interface_bonds(beam|layer)");
  REQUIRE(iface);
  const auto& law = iface->law().get<LinearBrittleLaw>();
  CHECK(law.S0 == Approx(1.0e9));
  CHECK(law.rt == Approx(0.1 * 1.005));
}

TEST_CASE("beam: stable step: groups on disjoint particles take the max, the interface adds", "[beam][interface]") {
  const Scene scene = parse_scene(beam_test::small_beam(true, true), "small.toml");
  const Assembly a = assemble(scene);
  double beam = 0, layer = 0, spanning = 0;
  for (const auto& e : a.simulation->effects()) {
    if (e->name() == "linear_bonds(beam)") beam = e->max_frequency_squared();
    else if (e->name() == "lennard_jones_bonds(layer)") layer = e->max_frequency_squared();
    else spanning += e->max_frequency_squared();
  }
  REQUIRE(beam > 0);
  REQUIRE(layer > 0);
  CHECK(a.stable_time_step == Approx(2.0 / std::sqrt(std::max(beam, layer) + spanning)));
  CHECK(a.stable_time_step > 2.0 / std::sqrt(beam + layer + spanning));
}
