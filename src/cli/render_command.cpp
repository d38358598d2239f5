// hlpm render RUN --time T: a frame of a finished (or stopped) run, drawn again from its
// snapshots.h5 with the renderer and the view the run's frames have.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/frame_options.hpp"
#include "io/csv_table.hpp"
#include "io/snapshot_reader.hpp"
#include "render/frame_recorder.hpp"
#include "render/module_loader.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

struct CrackRow {
  std::optional<std::array<double, 2>> tip;  // cm, when there was a main crack
  std::size_t broken_bonds = 0;
};

// The crack_tip.csv row nearest to t (s): the crack the run's frame at that time showed. A row
// without a tip (empty cells) is a time before the main crack.
CrackRow crack_at(const fs::path& csv, double t) {
  const CsvTable table = read_csv(csv);
  const std::size_t time = table.require_column("time_ms"), tip_x = table.require_column("tip_x_cm"),
                    tip_y = table.require_column("tip_y_cm"), broken = table.require_column("broken_bonds");
  CrackRow best_row;
  double best = INFINITY;
  for (const auto& row : table.rows) {
    if (!row[time]) continue;
    const double d = std::abs(*row[time] * 1e-3 - t);
    if (d >= best) continue;
    best = d;
    const bool tip = row[tip_x] && row[tip_y] && std::isfinite(*row[tip_x]) && std::isfinite(*row[tip_y]);
    best_row.tip = tip ? std::optional(std::array<double, 2>{*row[tip_x], *row[tip_y]}) : std::nullopt;
    best_row.broken_bonds = row[broken] ? static_cast<std::size_t>(*row[broken]) : 0;
  }
  return best_row;
}

}  // namespace

int render_command(const RenderOptions& options) {
  const fs::path dir = options.run;
  const fs::path scene_file = dir / "scene.toml";
  const fs::path h5 = dir / "snapshots.h5";
  const fs::path crack_csv = dir / "crack_tip.csv";
  for (const fs::path& p : {scene_file, h5, crack_csv})
    if (!fs::exists(p)) {
      std::cerr << "hlpm: " << p.string() << ": missing (a run directory with snapshots is needed)\n";
      return kExitBadInput;
    }
  char name[64];
  std::snprintf(name, sizeof name, "render_%gms.png", options.time_ms);
  const fs::path out = options.out.empty() ? dir / name : fs::path(options.out);
  if (fs::exists(out) && !options.force) {
    std::cerr << "hlpm: " << out.string() << ": exists; pass --force to replace it\n";
    return kExitBadInput;
  }
  try {
    const Scene scene = load_scene(scene_file.string());
    Assembly assembly = assemble(scene);
    const SnapshotReader reader(h5);
    const Snapshot snap = reader.read(reader.nearest(options.time_ms * 1e-3));

    RunOptions ro;
    ro.frames_every_ms = scene.output.frames_every_ms.value_or(render::kDefaultFrameIntervalMs);
    ro.frame_size = options.frame_size;
    const auto frames = frame_options(scene, ro, dir, assembly);
    const Simulation& sim = *assembly.simulation;
    const render::WorldRect bounds = render::run_view_bounds(sim, frames->end_time);

    // The snapshot's particles on the run's grid; absent points stay absent.
    const std::size_t n = sim.state().size();
    std::vector<double> x = sim.state().x, y = sim.state().y, density(n, 0.0);
    const std::size_t np = snap.grid_index.size();
    if (snap.position.size() != 2 * np || snap.fracture_density.size() != np)
      throw h5::Error(h5.string() + ": snapshot arrays of different lengths");
    for (std::size_t p = 0; p < np; ++p) {
      const auto k = static_cast<std::size_t>(snap.grid_index[p]);
      if (k >= n) throw h5::Error(h5.string() + ": a particle outside the scene's lattice (another scene?)");
      x[k] = snap.position[2 * p];
      y[k] = snap.position[2 * p + 1];
      density[k] = snap.fracture_density[p];
    }
    std::vector<std::uint32_t> bonds(snap.intact_pairs.size());
    for (std::size_t i = 0; i < bonds.size(); ++i)
      bonds[i] = static_cast<std::uint32_t>(snap.grid_index[static_cast<std::size_t>(snap.intact_pairs[i])]);

    render::FrameInput in;
    in.count = n;
    in.x = x.data();
    in.y = y.data();
    in.fracture_density = density.data();
    in.material = sim.body().material.data();
    in.particle_radius = 0.5 * sim.body().lattice.spacing;
    in.time = snap.time;
    in.title = frames->title;
    const CrackRow crack = crack_at(crack_csv, snap.time);
    in.tip = crack.tip;
    in.fit_bounds = bounds;
    if (frames->settings.bonds) {
      in.bond_ends = bonds.data();
      in.bond_count = bonds.size() / 2;
    }
    // The caption the run's frames carry, so a frame drawn again matches the run's own.
    char caption[160];
    if (crack.tip)
      std::snprintf(caption, sizeof caption, "tip x = %.2f cm   %zu broken bonds", (*crack.tip)[0], crack.broken_bonds);
    else
      std::snprintf(caption, sizeof caption, "no main crack   %zu broken bonds", crack.broken_bonds);
    in.caption = caption;

    auto renderer = render::load_frame_renderer(frames->settings);
    const fs::path tmp = out.string() + ".tmp.png";
    renderer->write_frame(in, tmp);
    fs::rename(tmp, out);
    std::cerr << "hlpm: snapshot at t = " << snap.time * 1e3 << " ms (nearest to " << options.time_ms << " ms) -> "
              << out.string() << "\n";
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace hlpm::cli
