#include <omp.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "core/units.hpp"
#include "io/run_directory.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "cli/stop_signal.hpp"
#include "study/study.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

int study_command(const StudyOptions& options) {
  Scene scene;
  study::StudyOptions so;
  if (!options.dt_fractions.empty()) so.dt_fractions = options.dt_fractions;
  if (!options.refinements.empty()) so.refinements = options.refinements;
  so.end_ms = options.end_ms;
  so.tip_times_ms = options.tip_times_ms;
  for (const auto& join : kCrackJoinNames)
    if (options.crack_join == join.name) so.crack_join = join.value;
  if (!options.precisions.empty()) {
    const auto has = [&](const char* p) {
      return std::find(options.precisions.begin(), options.precisions.end(), p) != options.precisions.end();
    };
    if (!has("double")) {
      std::cerr << "hlpm: --precision: double must be in the list: it is the reference of every axis\n";
      return kExitBadInput;
    }
    so.single_precision = has("single");
  }

  std::vector<study::Case> cases;
  std::vector<std::string> notes;
  std::vector<double> predicted;  // particle-steps of each run, from its first step
  std::vector<std::size_t> particles;
  if (const int rc = load_scenes(options.scene, [&] {
        scene = load_scene(resolve_scene(options.scene));
        cases = study::plan(scene, so, &notes);
        // Every run of the grid is assembled once before anything is written, so a scene that
        // cannot be refined stops here.
        for (const study::Case& c : cases) {
          const Assembly a = assemble(c.scene);
          particles.push_back(a.simulation->body().particle_count);
          predicted.push_back(static_cast<double>(particles.back()) * c.scene.time.end_ms * units::s_per_ms /
                              a.simulation->time_step());
        }
      }))
    return rc;
  if (options.threads > 0) omp_set_num_threads(options.threads);

  const fs::path dir = options.out.empty() ? fs::path("out") / "study" / scene.name : fs::path(options.out);
  try {
    prepare_run_directory(dir, options.force);
    write_file_atomically(dir / "scene.toml", scene.source_text);
    for (const study::Case& c : cases) fs::create_directories(dir / "runs" / c.id);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }

  double total = 0;
  for (double p : predicted) total += p;
  if (!options.quiet) {
    std::fprintf(stderr, "hlpm: study of %s: %zu runs, %.3g particle-steps in all (%d thread(s)) -> %s\n",
                 scene.name.c_str(), cases.size(), total, omp_get_max_threads(), dir.string().c_str());
    for (const std::string& n : notes) std::fprintf(stderr, "hlpm: note: %s\n", n.c_str());
  }

  install_stop_handlers();
  std::vector<study::CaseResult> results;
  double done = 0, wall = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const study::Case& c = cases[i];
    if (!options.quiet) {
      std::fprintf(stderr, "hlpm: [%zu/%zu] %s: %s axis, step fraction %g, %s precision, r0 = %g cm, %zu particles, %.3g particle-steps%s\n",
                   i + 1, cases.size(), c.id.c_str(), c.axis.c_str(), c.step_fraction, precision_name(c.precision), c.spacing_cm, particles[i],
                   predicted[i], c.reference ? " (reference)" : "");
      if (wall > 0 && done > 0)
        std::fprintf(stderr, "hlpm: study ETA %.0f s at the %.3g particle-steps/s so far\n",
                     (total - done) / (done / wall), done / wall);
    }
    Progress progress(c.scene.time.end_ms * units::s_per_ms, particles[i], options.quiet);
    try {
      results.push_back(study::run_case(c, dir / "runs" / c.id, &progress, &stop_requested()));
    } catch (const std::exception& e) {
      std::cerr << "\nhlpm: " << c.id << ": " << e.what() << "\n";
      return kExitSimulationFailed;
    }
    progress.finish();
    const study::CaseResult& r = results.back();
    done += predicted[i];
    wall += r.wall_s;
    if (stop_requested().load()) {
      std::cerr << "hlpm: study interrupted; the runs so far are in " << (dir / "runs").string() << "\n";
      return stop_exit_code();
    }
    if (!options.quiet)
      std::fprintf(stderr, "hlpm: [%zu/%zu] %s %s in %.2f s, %lld steps, %zu broken bonds\n", i + 1, cases.size(),
                   c.id.c_str(), r.status.c_str(), r.wall_s, static_cast<long long>(r.steps), r.broken_bonds);
    if (!r.failure.empty()) std::cerr << "hlpm: " << c.id << ": simulation failed: " << r.failure << "\n";
  }

  std::string plots;
  try {
    plots = study::write_study(dir, scene, so, cases, results, notes);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  if (!options.quiet) std::fprintf(stderr, "hlpm: study written (%s, %.1f s of runs): %s\n", plots.c_str(), wall,
                                   (dir / "study.md").string().c_str());
  for (const study::CaseResult& r : results)
    if (r.status != "completed") return kExitSimulationFailed;
  return kExitOk;
}

}  // namespace hlpm::cli
