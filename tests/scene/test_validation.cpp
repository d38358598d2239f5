// Every bad input is stopped before anything runs, with FILE:LINE: key: value: allowed range.
#include <catch2/catch.hpp>
#include <regex>

#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

const std::string kPlate = read_file(source_dir() + "/experiments/notched_plate_brittle.toml");

// The plate's scene with one line replaced (or, with no match, `extra` appended).
std::string with(const std::string& from, const std::string& to) {
  const auto at = kPlate.find(from);
  REQUIRE(at != std::string::npos);
  std::string s = kPlate;
  s.replace(at, from.size(), to);
  return s;
}

// 1-based line of the first occurrence of needle in text.
long line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

void expect(const std::string& text, const std::string& key, const std::string& value, const std::string& allowed,
            const std::string& at_text) {
  const std::string msg = error_of(text);
  INFO(msg);
  const std::string prefix = "bad.toml:" + std::to_string(line_of(text, at_text)) + ": " + key + ": " + value + ": ";
  CHECK(msg.rfind(prefix, 0) == 0);
  CHECK(msg.find(allowed) != std::string::npos);
}

}  // namespace

TEST_CASE("the predefined plates validate", "[scene]") {
  for (const char* name : {"ductile", "intermediate", "brittle"}) {
    const Scene s = load_scene(source_dir() + "/experiments/notched_plate_" + std::string(name) + ".toml");
    CHECK(s.name == "notched_plate_" + std::string(name));
    CHECK(s.lattice.spacing_cm == 0.2);
    REQUIRE(s.notches.size() == 1);
    CHECK(s.grips.size() == 2);
  }
}

TEST_CASE("crack.join accepts its three rules, the loose chain by default", "[scene]") {
  CHECK(parse_scene(kPlate, "plate.toml").crack.join == CrackJoin::LooseChain);
  const std::pair<const char*, CrackJoin> rules[] = {{"loose_chain", CrackJoin::LooseChain},
                                                     {"shared_particle", CrackJoin::SharedParticle},
                                                     {"neighbours", CrackJoin::Neighbours}};
  for (const auto& [rule, join] : rules) {
    const std::string text = kPlate + "\n[crack]\njoin = \"" + rule + "\"\n";
    CHECK(parse_scene(text, "plate.toml").crack.join == join);
  }
  const std::string bad = kPlate + "\n[crack]\njoin = \"bridges\"\n";
  expect(bad, "crack.join", "\"bridges\"", "loose_chain", "join = \"bridges\"");
}

TEST_CASE("time.precision is double by default, single on request, nothing else", "[scene][precision]") {
  CHECK(parse_scene(kPlate, "plate.toml").time.precision == Precision::Double);
  CHECK(parse_scene(with("step_fraction = 0.9", "step_fraction = 0.9\nprecision = \"single\""), "plate.toml")
            .time.precision == Precision::Single);
  const std::string bad = with("step_fraction = 0.9", "step_fraction = 0.9\nprecision = \"half\"");
  expect(bad, "time.precision", "\"half\"", "double", "precision = \"half\"");
}

TEST_CASE("an unknown key names the nearest valid one", "[scene]") {
  const std::string t = with("step_fraction = 0.9", "step_fractoin = 0.9");
  expect(t, "time.step_fractoin", "0.9", "unknown key (did you mean \"step_fraction\"?)", "step_fractoin");
  const std::string top = with("description =", "descripton = \"x\"\ndescription =");
  expect(top, "descripton", "\"x\"", "unknown key (did you mean \"description\"?)", "descripton");
}

TEST_CASE("wrong types are named", "[scene]") {
  expect(with("p = 7", "p = \"seven\""), "material[0].p", "\"seven\"", "a number", "p = \"seven\"");
  expect(with("end_ms = 12.0", "end_ms = true"), "time.end_ms", "true", "a number", "end_ms = true");
  expect(with("x_cm = [0.0, 64.1]", "x_cm = 64.0"), "region[0].x_cm", "64", "an array of two numbers",
         "x_cm = 64.0");
}

TEST_CASE("values out of range are stopped with the allowed range", "[scene]") {
  expect(with("q = 14", "q = 7"), "material[0].q", "7", "must exceed p", "q = 7");
  expect(with("q = 14", "q = 5"), "material[0].q", "5", "must exceed p", "q = 5");
  expect(with("p = 7", "p = 0.5"), "material[0].p", "0.5", "allowed range [1, 64]", "p = 0.5");
  expect(with("spacing_cm = 0.2", "spacing_cm = 0"), "lattice.spacing_cm", "0", "allowed range (0, 100]",
         "spacing_cm = 0");
  expect(with("spacing_cm = 0.2", "spacing_cm = -0.2"), "lattice.spacing_cm", "-0.2", "allowed range (0, 100]",
         "spacing_cm = -0.2");
  expect(with("youngs_modulus_GPa = 150.706", "youngs_modulus_GPa = 0"), "material[0].youngs_modulus_GPa", "0",
         "allowed range (0, 10000]", "youngs_modulus_GPa = 0");
  expect(with("density_g_cm3 = 2.0", "density_g_cm3 = -1"), "material[0].density_g_cm3", "-1",
         "allowed range (0, 1000]", "density_g_cm3 = -1");
  expect(with("step_fraction = 0.9", "step_fraction = 1.5"), "time.step_fraction", "1.5", "allowed range (0, 1]",
         "step_fraction = 1.5");
  expect(with("step_fraction = 0.9", "step_fraction = 0"), "time.step_fraction", "0", "allowed range (0, 1]",
         "step_fraction = 0");
  expect(with("poisson_ratio = 0.3333333333333333", "poisson_ratio = 0.4"), "material[0].poisson_ratio", "0.4",
         "allowed range (-1, 0.333333", "poisson_ratio = 0.4");
  expect(with("x_cm = [0.0, 0.8]", "x_cm = [0.0, 80.0]"), "notch[0].x_cm", "[0, 1.81865] to [80, 1.81865]",
         "a notch no longer than the body", "x_cm = [0.0, 80.0]");
}

TEST_CASE("NaN, infinity and absurd sizes are out of range", "[scene]") {
  expect(with("end_ms = 12.0", "end_ms = nan"), "time.end_ms", "nan", "allowed range", "end_ms = nan");
  expect(with("end_ms = 12.0", "end_ms = inf"), "time.end_ms", "inf", "allowed range", "end_ms = inf");
  expect(with("x_cm = [0.0, 64.1]", "x_cm = [0.0, 1e308]"), "region[0].x_cm", "1e+308", "allowed range",
         "x_cm = [0.0, 1e308]");
}

TEST_CASE("missing and malformed input", "[scene]") {
  expect(with("p = 7\n", ""), "material[0].p", "(missing)", "required", "[[material]]");
  const std::string syntax = with("q = 14", "q = = 14");
  const std::string msg = error_of(syntax);
  INFO(msg);
  CHECK(msg.rfind("bad.toml:" + std::to_string(line_of(syntax, "q = = 14")) + ": ", 0) == 0);
  CHECK(error_of(with("material = \"brittle\"", "material = \"glass\"")).find("one of \"brittle\"") !=
        std::string::npos);
}

TEST_CASE("a lattice too large for memory is refused with its estimate", "[scene]") {
  const std::string text = with("rows = [0, 20]", "rows = [0, 2000000]");
  const Scene s = parse_scene(text, "big.toml");
  try {
    assemble(s);
    FAIL("a 6.4e8-particle lattice was accepted");
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    INFO(msg);
    // Named at the spacing key's line, the value a user changes.
    CHECK(msg.rfind("big.toml:" + std::to_string(line_of(text, "spacing_cm")) + ": lattice.spacing_cm: ", 0) == 0);
    CHECK(msg.find("GiB") != std::string::npos);
  }
}
