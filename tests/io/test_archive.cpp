// Checkpoint fields: each part lists its fields once (transfer), so what a save writes is what
// a restore reads, under names; an archive that lacks a field is refused naming it.
#include <catch2/catch.hpp>

#include <cmath>
#include <deque>

#include "core/archive.hpp"
#include "io/checkpoint_file.hpp"
#include "io/h5.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

// One field of every kind a transfer carries.
struct Fields {
  double d = 0;
  std::int64_t i = 0;
  std::size_t count = 0;
  bool flag = false;
  std::optional<double> maybe;
  std::optional<std::array<double, 3>> point;
  std::vector<double> per_particle = std::vector<double>(4, 0.0);
  std::vector<std::size_t> counts;
  std::deque<std::array<double, 2>> pairs;
  std::string text;
  struct Point {
    double along = 0, across = 0;
  };
  std::vector<Point> points;
  EnergyReading energy;

  void transfer(Transfer& t) {
    t("d", d);
    t("i", i);
    t("count", count);
    t("flag", flag);
    t("maybe", maybe);
    t("point", point);
    t("per_particle", per_particle);
    t("counts", counts, Length::Any);
    t("pairs", pairs);
    t("text", text);
    t.records("points", points, &Point::along, &Point::across);
    t("energy", energy);
  }
};

Archive without(const Archive& a, const std::string& name) {
  Archive out;
  for (const auto& [key, array] : a.arrays())
    if (key != name) out.set(key, array);
  return out;
}

std::string beam_with_springs_and_contact() {
  std::string text = read_file(fs::path(source_dir()) / "experiments" / "ci" / "ci_beam_bare.toml");
  const std::string nu = "poisson_ratio = 0.3333333333333333";
  REQUIRE(text.find(nu) != std::string::npos);
  return text.replace(text.find(nu), nu.size(), "poisson_ratio = 0.2");
}

}  // namespace

TEST_CASE("archive: one transfer saves every kind of field under its name and restores it", "[archive]") {
  Fields a;
  a.d = 1.5;
  a.i = -7;
  a.count = 42;
  a.flag = true;
  a.maybe = 2.25;
  a.point = std::array<double, 3>{1, 2, 3};
  a.per_particle = {0.5, -0.0, 1e-300, 4};
  a.counts = {3, 1, 4};
  a.pairs = {{0.1, 10}, {0.2, 20}};
  a.text = "ran out of steps";
  a.points = {{1, 2}, {3, 4}, {5, 6}};
  a.energy.kinetic = 9;
  a.energy.initial = -1;
  Archive saved;
  save_fields(a, saved, "part/");
  CHECK(saved.has("part/d"));
  CHECK(saved.has("part/maybe.set"));
  CHECK(saved.has("part/energy/kinetic"));
  CHECK(saved.get<double>("part/points") == std::vector<double>{1, 2, 3, 4, 5, 6});

  Fields b;
  restore_fields(b, saved, "part/");
  CHECK(b.d == 1.5);
  CHECK(b.i == -7);
  CHECK(b.count == 42);
  CHECK(b.flag);
  CHECK(b.maybe == 2.25);
  CHECK(b.point == std::array<double, 3>{1, 2, 3});
  CHECK(b.per_particle == a.per_particle);
  CHECK(std::signbit(b.per_particle[1]));
  CHECK(b.counts == a.counts);
  CHECK(b.pairs == a.pairs);
  CHECK(b.text == a.text);
  REQUIRE(b.points.size() == 3);
  CHECK(b.points[2].along == 5);
  CHECK(b.points[2].across == 6);
  CHECK(b.energy.kinetic == 9);
  CHECK(b.energy.initial == -1);
  Archive again;
  save_fields(b, again, "part/");
  CHECK(again.arrays() == saved.arrays());

  // Unset optionals come back unset.
  Fields empty;
  Archive e;
  save_fields(empty, e);
  Fields c = a;
  restore_fields(c, e);
  CHECK_FALSE(c.maybe);
  CHECK_FALSE(c.point);
}

TEST_CASE("archive: a missing field, another type or another length is refused, naming the field", "[archive]") {
  Fields a;
  Archive saved;
  save_fields(a, saved, "part/");
  Fields b;
  CHECK_THROWS_WITH(restore_fields(b, without(saved, "part/energy/released"), "part/"),
                    Catch::Contains("'part/energy/released' is missing"));
  Archive wrong_type = saved;
  wrong_type.set("part/d", std::vector<std::int64_t>{1});
  CHECK_THROWS_WITH(restore_fields(b, wrong_type, "part/"), Catch::Contains("'part/d' has another type"));
  // A per-particle array is restored only at the length it was built with; a list may grow.
  Archive longer = saved;
  longer.set("part/per_particle", std::vector<double>(5, 0.0));
  CHECK_THROWS_WITH(restore_fields(b, longer, "part/"), Catch::Contains("'part/per_particle' holds 5 values, expected 4"));
  Archive odd = saved;
  odd.set("part/pairs", std::vector<double>(3, 0.0));
  CHECK_THROWS_WITH(restore_fields(b, odd, "part/"), Catch::Contains("'part/pairs'"));
}

TEST_CASE("archive: every field a simulation and its tracker save, their restore reads", "[archive][checkpoint]") {
  // The beam with angular springs, contact and rigid tools: every effect with a state of its own.
  const Scene scene = parse_scene(beam_with_springs_and_contact(), "beam.toml");
  Assembly a = assemble(scene);
  for (int k = 0; k < 200; ++k) a.simulation->step(k % 50 == 0);
  Archive saved;
  a.simulation->save(saved);
  a.tracker->save(saved);
  bool springs = false, contact = false;
  for (const auto& [name, array] : saved.arrays()) {
    springs = springs || name.find("angular_springs") != std::string::npos;
    contact = contact || name.find("_contact/") != std::string::npos;
  }
  CHECK(springs);
  CHECK(contact);
  // Restoring from the whole archive works; from one lacking any single field, it is refused
  // with that field's name: no field is saved and not read back.
  Assembly b = assemble(scene);
  b.simulation->restore(saved);
  b.tracker->restore(saved);
  for (const auto& [name, array] : saved.arrays()) {
    INFO(name);
    Assembly c = assemble(scene);
    const Archive lacking = without(saved, name);
    bool refused = false;
    try {
      c.simulation->restore(lacking);
      c.tracker->restore(lacking);
    } catch (const Archive::Mismatch& e) {
      refused = std::string(e.what()).find("'" + name + "'") != std::string::npos;
    }
    CHECK(refused);
  }
}

TEST_CASE("archive: a checkpoint of the positional layout (version 1) is refused with both versions named", "[archive][checkpoint]") {
  TempDir tmp("archive_v1");
  const fs::path file = tmp.path / "checkpoint.h5";
  {
    h5::File f(file, h5::File::Mode::Create);
    f.attribute("/", "format", std::string("hlpm checkpoint"));
    f.attribute("/", "version", std::int64_t{1});
    f.close();
  }
  CheckpointHeader header;
  CHECK_THROWS_WITH(read_checkpoint(file, header), Catch::Contains("checkpoint version 1, this hlpm reads version 2"));
}

TEST_CASE("archive: every field the run loop saves, its resume reads", "[archive][checkpoint]") {
  const Scene scene = parse_scene(read_file(fs::path(source_dir()) / "experiments" / "ci" / "ci_plate_brittle.toml"),
                                  "plate.toml");
  struct Keep final : CheckpointSink {
    Archive last;
    void write(const Archive& a) override { last = a; }
  } sink;
  struct Quiet final : RunObserver {
    void on_sample(const Sample&, const Simulation&) override {}
  } quiet;
  // Past initiation (1.6 ms), so that the crack history's optional times are set.
  Assembly a = assemble(scene);
  RunControl control = a.control;
  control.end_time = 1.8e-3;
  RunExtras extras;
  extras.checkpoints = &sink;
  extras.checkpoint_interval = 1.7e-3;
  run(*a.simulation, *a.tracker, control, quiet, extras);
  REQUIRE(sink.last.has("loop/summary/crack_initiation_time.set"));
  CHECK(sink.last.get<std::int64_t>("loop/summary/crack_initiation_time.set") == std::vector<std::int64_t>{1});
  std::size_t loop_fields = 0;
  for (const auto& [name, array] : sink.last.arrays()) {
    if (name.rfind("loop/", 0) != 0) continue;
    ++loop_fields;
    INFO(name);
    Assembly b = assemble(scene);
    const Archive lacking = without(sink.last, name);
    RunExtras resume;
    resume.resume = &lacking;
    CHECK_THROWS_WITH(run(*b.simulation, *b.tracker, control, quiet, resume), Catch::Contains("'" + name + "'"));
  }
  CHECK(loop_fields > 20);
}
