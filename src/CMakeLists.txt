# The solver core: knows nothing of files, scenes or rendering.
add_library(hlpm_core STATIC
  core/lattice.cpp
  core/lennard_jones_law.cpp
  core/linear_brittle_law.cpp
  core/cohesive_law.cpp
  core/bond_scatter.cpp
  core/materials.cpp
  core/body.cpp
  core/hole_field.cpp
  core/axial_bonds.cpp
  core/row_pass.cpp
  core/angular_springs.cpp
  core/contact.cpp
  core/rigid_tools.cpp
  core/rigid_indenter.cpp
  core/calibration.cpp
  core/damping.cpp
  core/prescribed_motion.cpp
  core/edge_traction.cpp
  core/stable_step.cpp
  core/crack_join.cpp
  core/crack_tracker.cpp
  core/wave_speeds.cpp
  core/simulation.cpp
  core/run_loop.cpp
  core/version.cpp
)
target_include_directories(hlpm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE hlpm_warnings hlpm_fp)
set_source_files_properties(core/version.cpp PROPERTIES COMPILE_DEFINITIONS HLPM_VERSION="${PROJECT_VERSION}")
# GCC 12 reports false "may be used uninitialized" inside its own avx512fintrin.h for Eigen's
# AVX-512 paths; the tracker's small least-squares fit is the only user.
set_source_files_properties(core/crack_tracker.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
if(HLPM_VECTOR_REPORT)
  set_source_files_properties(core/axial_bonds.cpp PROPERTIES COMPILE_OPTIONS "-fopt-info-vec-optimized")
endif()

# Scene files: TOML -> validated definition -> assembled simulation.
add_library(hlpm_scene STATIC
  scene/toml_reader.cpp
  scene/scene_loader.cpp
  scene/assemble.cpp
  scene/edges.cpp
  scene/build_supports.cpp
  scene/build_loads.cpp
  scene/build_tractions.cpp
  scene/build_run.cpp
  scene/build_indenter.cpp
  scene/virtual_test.cpp
)
target_include_directories(hlpm_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_scene PUBLIC hlpm_core tomlplusplus::tomlplusplus PRIVATE hlpm_warnings hlpm_fp)

# Outputs: CSV, JSON, run directories.
add_library(hlpm_io STATIC
  io/gnuplot.cpp
  io/run_directory.cpp
  io/csv_writer.cpp
  io/csv_table.cpp
  io/run_recorder.cpp
  io/load_recorder.cpp
  io/break_recorder.cpp
  io/crack_list.cpp
  io/hole_list.cpp
  io/indenter_recorder.cpp
  io/compare.cpp
  io/h5.cpp
  io/checkpoint_file.cpp
  io/snapshot_writer.cpp
  io/snapshot_reader.cpp
)
target_include_directories(hlpm_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_io PUBLIC hlpm_core nlohmann_json::nlohmann_json HDF5::HDF5 PRIVATE tomlplusplus::tomlplusplus hlpm_warnings)

# The run service: an assembled scene into a run directory (recorders, frames, checkpoints,
# summary.json), for every command that runs scenes.
add_library(hlpm_run STATIC run/run_service.cpp)
target_include_directories(hlpm_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_run PUBLIC hlpm_io hlpm_scene hlpm_frames PRIVATE hlpm_warnings)

# Parameter sweeps: a scene over values of its keys, a run directory each, and their table;
# the pool that runs a study's runs and the reporting (CSV, markdown, gnuplot) of both.
add_library(hlpm_sweep STATIC sweep/sweep.cpp sweep/report.cpp sweep/pool.cpp)
target_include_directories(hlpm_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_sweep PUBLIC hlpm_io nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus hlpm_warnings)

# The accuracy/cost study: a scene over time-step fractions and lattice spacings, in-process,
# on the sweep's pool and reporting.
add_library(hlpm_study STATIC study/study.cpp)
target_include_directories(hlpm_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_study PUBLIC hlpm_run hlpm_sweep PRIVATE hlpm_warnings)

add_library(hlpm_cli_lib STATIC
  cli/commands.cpp
  cli/progress.cpp
  cli/run_command.cpp
  cli/calibrate_command.cpp
  cli/virtual_test_command.cpp
  cli/frame_options.cpp
  cli/compare_command.cpp
  cli/render_command.cpp
  cli/stop_signal.cpp
  cli/study_command.cpp
  cli/sweep_command.cpp
)
target_include_directories(hlpm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hlpm_cli_lib PUBLIC hlpm_run hlpm_study hlpm_sweep CLI11::CLI11 PRIVATE hlpm_warnings)
target_compile_definitions(hlpm_cli_lib PRIVATE HLPM_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")

add_executable(hlpm cli/main.cpp)
target_link_libraries(hlpm PRIVATE hlpm_cli_lib hlpm_warnings)
set_target_properties(hlpm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
