#include "cli/commands.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/version.hpp"
#include "render/frame_recorder.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

std::string experiments_dir() {
  if (const char* env = std::getenv("HLPM_EXPERIMENTS")) return env;
  return HLPM_EXPERIMENTS_DIR;
}

std::string resolve_scene(const std::string& arg) {
  if (fs::exists(arg)) return arg;
  const fs::path named = fs::path(experiments_dir()) / (arg + ".toml");
  if (arg.find('/') == std::string::npos && fs::exists(named)) return named.string();
  return arg;  // the loader reports it as unreadable
}

int load_scenes(const std::string& scene_arg, const std::function<void()>& load) {
  try {
    load();
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << scene_arg << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

int list_command() {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(experiments_dir(), ec))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  if (ec) {
    std::cerr << "hlpm: " << experiments_dir() << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      const Scene s = load_scene(f.string());
      std::cout << s.name << std::string(s.name.size() < 30 ? 30 - s.name.size() : 1, ' ') << s.description << "\n";
    } catch (const std::exception& e) {
      std::cout << f.stem().string() << "  (invalid: " << e.what() << ")\n";
    }
  }
  return kExitOk;
}

namespace {
// --frame-size WxH.
std::array<int, 2> parse_frame_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 200 || w > 8192 ||
      h < 150 || h > 8192)
    throw CLI::ValidationError("--frame-size", text + ": WxH in pixels, W in [200, 8192], H in [150, 8192]");
  return {w, h};
}

// --precision double|single.
Precision parse_precision(const std::string& text) {
  for (const auto& n : kPrecisionNames)
    if (text == n.name) return n.value;
  throw CLI::ValidationError("--precision", text + ": one of double, single");
}
// `hlpm run`: its options and exit codes.
CLI::App* add_run_options(CLI::App& app, RunOptions& run) {
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scene (a file, or a predefined experiment's name)");
  run_cmd->add_option("scene", run.scene, "Scene file or experiment name (with --resume: optional, checked)");
  run_cmd->add_option("--out", run.out, "Run directory (default: out/<scene name>; never replaced without --force)");
  run_cmd->add_option("--threads", run.threads,
                      "Worker threads (default: OpenMP's, OMP_NUM_THREADS or every core; lattices under 32,768 "
                      "grid points run on one); outputs are identical for any count")
      ->check(CLI::Range(1, 1024));
  run_cmd->add_flag("--force", run.force, "Replace an existing run directory");
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");
  run_cmd->add_option("--frames-every", run.frames_every_ms,
                      "Write DIR/frames/frame_NNNNNN.png every MS of simulated time, and the last state "
                      "(default: the scene's output.frames_every_ms, else 0.05 once any frame option is given)")
      ->type_name("MS")
      ->check(CLI::Range(1e-9, 1e6));
  run_cmd
      ->add_option_function<std::string>(
          "--frame-size",
          [&run](const std::string& text) { run.frame_size = parse_frame_size(text); },
          "Frame size in pixels (default: the scene's output.frame_size, else 1920x1080)")
      ->type_name("WxH");
  run_cmd->add_flag("--video", run.video,
                    "Also assemble DIR/animation.mp4 and DIR/animation.gif with ffmpeg (implies frames)");
  run_cmd->add_flag("--closeup-frames", run.closeup_frames,
                    "Also write DIR/frames/closeup_NNNNNN.png, the crack-tip close-up alone (implies frames)");
  run_cmd->add_option("--frame-threads", run.frame_threads,
                      "Threads that draw and write frames (default: the cores the solver leaves free, plus one "
                      "that works only while the run would wait for frames; at most 4); frames are identical for "
                      "any count")
      ->check(CLI::Range(1, render::kMaxFrameThreads));
  run_cmd->add_option("--snapshots-every", run.snapshots_every_ms,
                      "Write DIR/snapshots.h5 (H5MD) and snapshots.xdmf every MS of simulated time; 0: none "
                      "(default: the scene's output.snapshots_every_ms, 0.5)")
      ->type_name("MS")
      ->check(CLI::Range(0.0, 1e6));
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every_ms,
                      "Write DIR/checkpoint.h5 every MS of simulated time; 0: only when stopped by a signal "
                      "(default: the scene's output.checkpoint_every_ms, 1.0)")
      ->type_name("MS")
      ->check(CLI::Range(0.0, 1e6));
  run_cmd
      ->add_option_function<std::string>(
          "--precision", [&run](const std::string& text) { run.precision = parse_precision(text); },
          "Arithmetic of the bond forces, double or single (default: the scene's time.precision, double; "
          "docs/model.md 2.1)")
      ->type_name("P");
  run_cmd->add_option("--resume", run.resume,
                      "Continue the run in DIR from DIR/checkpoint.h5 (refused if the scene changed)")
      ->type_name("DIR");
  run_cmd->footer("Exit codes: 0 completed; 1 the simulation failed or an output could not be written (the outputs so\n"
                  "far are kept, summary.json says why); 2 bad input (scene, options, run directory, a resume the\n"
                  "checkpoint does not fit); 130/143 stopped by SIGINT/SIGTERM after a checkpoint: continue with\n"
                  "`hlpm run --resume DIR`.");
  return run_cmd;
}

// `hlpm render`: its options and exit codes.
CLI::App* add_render_options(CLI::App& app, RenderOptions& ren) {
  CLI::App* ren_cmd = app.add_subcommand("render", "Render a frame of a finished run from its snapshots.h5");
  ren_cmd->add_option("run", ren.run, "Run directory")->required();
  ren_cmd->add_option("--time", ren.time_ms, "Simulated time, ms: the snapshot nearest to it")->required()
      ->check(CLI::Range(0.0, 1e9));
  ren_cmd->add_option("--out", ren.out, "PNG to write (default RUN/render_<time>ms.png)")->type_name("FILE");
  ren_cmd
      ->add_option_function<std::string>(
          "--frame-size",
          [&ren](const std::string& text) { ren.frame_size = parse_frame_size(text); },
          "Frame size in pixels (default: the run's, or 1920x1080)")
      ->type_name("WxH");
  ren_cmd->add_flag("--force", ren.force, "Replace an existing PNG");
  ren_cmd->footer("Exit codes: 0 written; 2 the frame could not be made (no snapshots, an existing PNG without\n"
                  "--force, a scene or renderer error).");
  return ren_cmd;
}

// `hlpm calibrate`: its options and exit codes.
CLI::App* add_calibrate_options(CLI::App& app, CalibrateOptions& cal) {
  CLI::App* cal_cmd = app.add_subcommand("calibrate", "Print the calibrated material constants and stable steps");
  cal_cmd->add_option("scene", cal.scene, "Scene whose materials to calibrate (default: the paper's three)");
  cal_cmd->add_flag("--json", cal.json, "Print JSON");
  cal_cmd->add_option("--test", cal.test, "Virtual tension test of a material of SCENE: measured E, nu, strength")
      ->type_name("SCENE");
  cal_cmd->add_option("--material", cal.material, "The material to test (with --test)")->type_name("NAME");
  cal_cmd->add_option("--calibration", cal.calibration,
                      "Override the material's calibration (with --test; default: the scene's material.calibration)")
      ->check(CLI::IsMember({"paper", "lattice-exact"}));

  cal_cmd->footer("Exit codes: 0 done; 1 the virtual test's simulation failed; 2 bad input (scene, material).");
  return cal_cmd;
}

// `hlpm compare`: its options and exit codes.
CLI::App* add_compare_options(CLI::App& app, CompareOptions& cmp) {
  CLI::App* cmp_cmd = app.add_subcommand("compare", "Compare a run directory with a reference run within tolerances");
  cmp_cmd->add_option("run", cmp.run, "Run directory")->required();
  cmp_cmd->add_option("reference", cmp.reference, "Reference run directory")->required();
  cmp_cmd->add_option("--tolerances", cmp.tolerances, "TOML file overriding the default tolerances")->type_name("FILE");
  cmp_cmd->add_option("--report", cmp.report, "Where report.md, report.json and diff images go (default RUN/compare)")
      ->type_name("DIR");
  cmp_cmd->footer("Exit codes: 0 within tolerance; 1 out of tolerance (each failure on an `out of tolerance:` line);\n"
                  "2 bad input (a missing or unreadable file, a bad tolerance file, mismatched runs).");
  return cmp_cmd;
}

// `hlpm study`: its options and exit codes.
CLI::App* add_study_options(CLI::App& app, StudyOptions& study) {
  CLI::App* study_cmd = app.add_subcommand(
      "study", "Accuracy against cost: the scene over time-step fractions and lattice spacings");
  study_cmd->add_option("scene", study.scene, "Scene file or experiment name")->required();
  study_cmd->add_option("--out", study.out, "Study directory (default: out/study/<scene name>)");
  study_cmd->add_option("--jobs", study.jobs,
                        "Runs at a time, the largest first (default 1); the results are the same for any count")
      ->check(CLI::Range(1, 1024));
  study_cmd->add_option("--threads", study.threads,
                        "Worker threads of each run (default: OpenMP's, divided among the jobs)")
      ->check(CLI::Range(1, 1024));
  study_cmd->add_flag("--force", study.force, "Replace an existing study directory");
  study_cmd->add_flag("--quiet", study.quiet, "No progress output");
  study_cmd->add_option("--dt-fractions", study.dt_fractions,
                        "Step fractions of the stable limit at the scene's r0; the smallest is the reference "
                        "(default 0.8,0.4,0.2,0.1,0.05)")
      ->delimiter(',')
      ->type_name("F,F,...")
      ->check(CLI::Range(1e-6, 1.0));
  study_cmd->add_option("--refine", study.refinements,
                        "Lattice refinements n (spacing r0/n) at the scene's step fraction; the largest is the "
                        "reference (default 1,2,4)")
      ->delimiter(',')
      ->type_name("N,N,...")
      ->check(CLI::Range(1, 64));
  study_cmd->add_option("--end-ms", study.end_ms, "Simulated window of every run (default: the scene's time.end_ms)")
      ->type_name("MS")
      ->check(CLI::Range(1e-9, 1e6));
  study_cmd->add_option("--tip-times", study.tip_times_ms,
                        "Times at which the tips are compared (default: four, from the dt reference's initiation "
                        "to the end)")
      ->delimiter(',')
      ->type_name("MS,MS,...")
      ->check(CLI::Range(0.0, 1e6));
  std::vector<std::string> joins;
  for (const auto& j : kCrackJoinNames) joins.emplace_back(j.name);
  study_cmd->add_option("--crack-join", study.crack_join, "Override the scene's crack.join (default: the scene's)")
      ->check(CLI::IsMember(joins));
  study_cmd->add_option("--precision", study.precisions,
                        "Precisions of the bond forces: double (the dt and r0 axes, always) and single (the precision "
                        "axis: single at each dt fraction and the scene's own) (default double,single)")
      ->delimiter(',')
      ->type_name("P,P")
      ->check(CLI::IsMember({"double", "single"}));
  study_cmd->footer("Exit codes: 0 every run completed; 1 a run failed or an output could not be written; 2 bad\n"
                    "input; 130/143 stopped by SIGINT/SIGTERM (the runs so far are kept).");
  return study_cmd;
}

// `hlpm sweep`: its options and exit codes.
CLI::App* add_sweep_options(CLI::App& app, SweepOptions& sw) {
  CLI::App* sw_cmd = app.add_subcommand(
      "sweep", "The scene over values of its numeric keys (product or zip, seeds), a run directory each");
  sw_cmd->add_option("scene", sw.scene, "Scene file or experiment name (not with --collect)");
  sw_cmd
      ->add_option_function<std::string>(
          "--set", [&sw](const std::string& t) { sw.sets.emplace_back(false, t); },
          "An axis: KEY=V1,V2,... with KEY a table path, e.g. material.brittle.p, time.end_ms, "
          "grip.top.velocity_cm_s[1] (an array of tables by name, edge or index); repeat for more axes")
      ->type_name("KEY=V,...")
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sw_cmd
      ->add_option_function<std::string>(
          "--with", [&sw](const std::string& t) { sw.sets.emplace_back(true, t); },
          "KEY=W1,W2,...: a key that takes its values together with the --set before it (as many values)")
      ->type_name("KEY=W,...")
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sw_cmd->add_flag("--zip", sw.zip, "Step all axes together (each has as many values) instead of their product");
  sw_cmd->add_option("--seeds", sw.seeds, "Each point with disorder seeds 1..N (every material's disorder.seed)")
      ->check(CLI::Range(1, 100000));
  sw_cmd->add_option("--jobs", sw.jobs, "Runs at a time (default 1)")->check(CLI::Range(1, 1024));
  sw_cmd->add_option("--threads", sw.threads, "Threads of each run (default: the cores divided among the jobs)")
      ->check(CLI::Range(1, 1024));
  sw_cmd->add_option("--out", sw.out, "Sweep directory (default: out/sweep/<scene name>); an existing one of the "
                                      "same sweep continues with the runs still to do");
  sw_cmd->add_flag("--force", sw.force, "Replace a directory that holds another sweep");
  sw_cmd->add_flag("--quiet", sw.quiet, "No progress output");
  sw_cmd->add_flag("--plan-only", sw.plan_only,
                   "Write the plan, the points' scenes, DIR/jobs.txt (GNU parallel) and DIR/sweep.slurm; run nothing");
  sw_cmd->add_option("--hlpm", sw.hlpm, "The hlpm that jobs.txt runs (default: this one, by its absolute path)")
      ->type_name("PATH");
  sw_cmd->add_option("--collect", sw.collect, "Rebuild DIR/sweep.csv, sweep.md and the plots from DIR's runs")
      ->type_name("DIR");
  sw_cmd->footer("Writes DIR/sweep.json (the plan), DIR/scenes/ID.toml, DIR/jobs.txt and DIR/sweep.slurm (the runs to\n"
                 "do), DIR/runs/ID/ (hlpm run's outputs), DIR/logs/, DIR/sweep.csv, DIR/sweep.md, DIR/plots/\n"
                 "(docs/sweeps.md).\n"
                 "Exit codes: 0 every run completed; 1 a run failed; 2 bad input (a key that leads nowhere, a value\n"
                 "out of range: the first such point is named); 130/143 stopped (the same command continues).");
  return sw_cmd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hlpm: dynamic fracture with the hybrid lattice particle model"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hlpm ") + hlpm_version());
  app.footer("Exit codes: 0 done; 1 a simulation failed or an output could not be written (compare: out of\n"
             "tolerance); 2 bad input; 130/143 stopped by SIGINT/SIGTERM. `hlpm COMMAND --help` for each command.\n"
             "Documentation: README.md and docs/ in the source tree.");

  RunOptions run;
  CLI::App* run_cmd = add_run_options(app, run);

  RenderOptions ren;
  CLI::App* ren_cmd = add_render_options(app, ren);

  CalibrateOptions cal;
  CLI::App* cal_cmd = add_calibrate_options(app, cal);

  app.add_subcommand("list", "List the predefined experiments")->footer("Exit codes: 0 done; 2 no experiments directory.");

  CompareOptions cmp;
  CLI::App* cmp_cmd = add_compare_options(app, cmp);

  StudyOptions study;
  CLI::App* study_cmd = add_study_options(app, study);

  SweepOptions sw;
  CLI::App* sw_cmd = add_sweep_options(app, sw);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  if (run_cmd->parsed()) {
    if (run.scene.empty() && run.resume.empty()) {
      std::cerr << "hlpm run: a scene is required (or --resume DIR)\n";
      return kExitBadInput;
    }
    return run_command(run);
  }
  if (ren_cmd->parsed()) return render_command(ren);
  if (study_cmd->parsed()) return study_command(study);
  if (sw_cmd->parsed()) return sweep_command(sw);
  if (cal_cmd->parsed()) return calibrate_command(cal);
  if (cmp_cmd->parsed()) return compare_command(cmp);
  return list_command();
}

}  // namespace hlpm::cli
