#pragma once
// Small builders shared by the tests: scenes from text, tiny bodies, direct simulations.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "core/axial_bonds.hpp"
#include "core/body.hpp"
#include "core/simulation.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::test {

inline std::string source_dir() { return HLPM_SOURCE_DIR; }
inline std::string hlpm_binary() { return HLPM_BINARY; }

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// A fresh, empty directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() / ("hlpm-test-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// A prefix for an hlpm command line that makes every lattice, however small, split its loops
// between the threads (HLPM_MIN_PARALLEL_POINTS, docs/verification.md): without it the
// thousand-point test scenes run on one thread whatever --threads says, and a test of thread
// independence compares one thread with one thread. Waiting threads sleep: on a loaded machine
// a thread spinning at a barrier for a descheduled partner makes a small run 10x slower.
inline std::string split_threads() { return "HLPM_MIN_PARALLEL_POINTS=1 OMP_WAIT_POLICY=passive "; }

// Runs a shell command and returns its exit status (not the raw wait status).
inline int run_shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The message a scene's text is refused with (read as bad.toml), or "(accepted)".
inline std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A single-material body on an nx by ny grid, with every bond.
inline Body grid_body(const Material& m, double r0, int nx, int ny) {
  BodyDefinition def;
  def.spacing = r0;
  def.materials = {m};
  Region r;
  r.x_max = r0 * (nx - 0.5);  // odd rows, shifted by r0/2, keep their nx-th particle
  r.y_max = r0 * std::sqrt(3.0) / 2.0 * (ny - 1);
  def.regions = {r};
  return build_body(def);
}

inline Material linear_material(double E_dyn_cm2, double failure_strain, double density, double r0) {
  Material m;
  m.name = "linear";
  m.density = density;
  m.law = linear_brittle_from_modulus(r0, E_dyn_cm2, failure_strain * E_dyn_cm2, 0.0);
  return m;
}

inline Material lj_material(double p, double q, double E_dyn_cm2, double density, double r0) {
  Material m;
  m.name = "lj";
  m.density = density;
  m.law = lennard_jones_from_modulus(p, q, r0, E_dyn_cm2);
  return m;
}

// A simulation of one material's axial bonds on the body, at the given time step.
inline std::unique_ptr<Simulation> bonds_only(Body body, double dt, double max_compression = 0.5) {
  const Material m = body.materials.front();
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<AxialBonds>("bonds", body.lattice, m.law, body.bond,
                                                 particle_mass(m.density, body.lattice.spacing), max_compression));
  SimulationOptions options;
  options.time_step = dt;
  options.max_compression = max_compression;
  return std::make_unique<Simulation>(std::move(body), std::move(effects), std::vector<PrescribedMotion>{}, options);
}

}  // namespace hlpm::test
