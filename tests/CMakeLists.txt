find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main for every test executable (Debian's libCatch2WithMain has no benchmarks).
add_library(hlpm_test_main STATIC test_main.cpp)
target_link_libraries(hlpm_test_main PUBLIC Catch2::Catch2)

# Seconds a test case may take; the sanitized build runs the solver several times slower.
if(HLPM_SANITIZE)
  set(HLPM_TEST_TIMEOUT 1800)
else()
  set(HLPM_TEST_TIMEOUT 600)
endif()

# hlpm_test(NAME SOURCES... LIBS libs...): one executable, its test cases registered with CTest.
function(hlpm_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hlpm_test_main ${T_LIBS} hlpm_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HLPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HLPM_BINARY="$<TARGET_FILE:hlpm>")
  add_dependencies(${name} hlpm)
  # -w NoTests: an executable that runs no test fails instead of passing silently.
  catch_discover_tests(${name} EXTRA_ARGS -w NoTests PROPERTIES TIMEOUT ${HLPM_TEST_TIMEOUT})
endfunction()

hlpm_test(test_core SOURCES
  core/test_materials.cpp
  core/test_leapfrog.cpp
  core/test_stable_step.cpp
  core/test_bonds.cpp
  core/test_bond_rows.cpp
  core/test_crack_tracker.cpp
  core/test_disjoint_sets.cpp
  core/test_wave_speeds.cpp
  core/test_step_alone.cpp
  core/test_energy.cpp
  core/test_scatter.cpp
  core/test_precision.cpp
  LIBS hlpm_scene)
hlpm_test(test_scene SOURCES scene/test_validation.cpp scene/test_shapes.cpp scene/test_indenter.cpp LIBS hlpm_scene)
hlpm_test(test_benchmarks SOURCES benchmarks/test_fracture_energy.cpp benchmarks/test_edge_loads.cpp benchmarks/test_benchmark_scenes.cpp
  LIBS hlpm_scene nlohmann_json::nlohmann_json)
hlpm_test(test_cli SOURCES cli/test_run.cpp cli/test_bad_input.cpp cli/test_faults.cpp cli/test_crack_record.cpp LIBS hlpm_scene nlohmann_json::nlohmann_json)
hlpm_test(test_render SOURCES render/test_render.cpp render/test_render_cli.cpp LIBS hlpm_render)
hlpm_test(test_beam SOURCES
  beam/test_angular_springs.cpp
  beam/test_interface.cpp
  beam/test_contact.cpp
  beam/test_supports_load.cpp
  beam/test_virtual_test.cpp
  beam/test_beam_run.cpp
  beam/test_beam_theory.cpp
  beam/test_beam_physics.cpp
  LIBS hlpm_scene hlpm_io nlohmann_json::nlohmann_json)
hlpm_test(test_compare SOURCES compare/test_compare.cpp compare/test_tolerances.cpp compare/test_reference_properties.cpp compare/test_shape_references.cpp
  LIBS hlpm_render hlpm_scene nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
hlpm_test(test_cohesive SOURCES cohesive/test_cohesive_law.cpp cohesive/test_cohesive_beam.cpp
  LIBS hlpm_scene hlpm_io nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
hlpm_test(test_study SOURCES study/test_study.cpp LIBS hlpm_study)
hlpm_test(test_hard SOURCES hard/test_hard_cases.cpp hard/test_crushing.cpp LIBS hlpm_scene nlohmann_json::nlohmann_json)
hlpm_test(test_snapshots SOURCES snapshots/test_checkpoint.cpp LIBS hlpm_scene hlpm_io)
# Checkpoint fields by name and the one CSV reader; the builders assemble() composes; render.
hlpm_test(test_io SOURCES io/test_archive.cpp io/test_csv_table.cpp LIBS hlpm_scene hlpm_io)
hlpm_test(test_builders SOURCES scene/test_builders.cpp LIBS hlpm_scene)
hlpm_test(test_render_command SOURCES cli/test_render_command.cpp LIBS hlpm_scene)
# ParaView (pvpython, from python3-paraview) reads snapshots.xdmf as a user's ParaView does.
hlpm_test(test_paraview SOURCES snapshots/test_paraview.cpp LIBS hlpm_scene)
# GCC 12 warns falsely on "literal" + std::string (GCC bug 105329); this file builds its
# command lines so throughout.
set_source_files_properties(snapshots/test_checkpoint.cpp snapshots/test_paraview.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)

# The XDMF reference library (libxdmf-dev) reads snapshots.xdmf in the snapshot tests.
find_path(XDMF_INCLUDE_DIR XdmfReader.hpp REQUIRED)
find_library(XDMF_LIBRARY Xdmf PATHS /usr/lib/x86_64-linux-gnu/xdmf/serial NO_DEFAULT_PATH REQUIRED)
find_library(XDMF_CORE_LIBRARY XdmfCore PATHS /usr/lib/x86_64-linux-gnu/xdmf/serial NO_DEFAULT_PATH REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(Boost REQUIRED)
add_executable(xdmf_read snapshots/xdmf_read.cpp)
target_include_directories(xdmf_read SYSTEM PRIVATE ${LIBXML2_INCLUDE_DIRS})
target_link_libraries(xdmf_read PRIVATE ${XDMF_LIBRARY} ${XDMF_CORE_LIBRARY} HDF5::HDF5)
get_filename_component(XDMF_LIBRARY_DIR ${XDMF_LIBRARY} DIRECTORY)
set_target_properties(xdmf_read PROPERTIES BUILD_RPATH ${XDMF_LIBRARY_DIR})
foreach(t test_snapshots test_cli)
  target_compile_definitions(${t} PRIVATE HLPM_XDMF_READ="$<TARGET_FILE:xdmf_read>")
  add_dependencies(${t} xdmf_read)
endforeach()
hlpm_test(test_sweep SOURCES sweep/test_sweep.cpp LIBS hlpm_sweep hlpm_scene)

# Every input in tests/fuzz/corpus/ (what make fuzz found, and inputs written to reach the
# loader's edges) through the fuzz target, built without libFuzzer, against the outcome
# tests/fuzz/expected.txt records for it.
add_executable(fuzz_replay fuzz/replay.cpp fuzz/fuzz_scene.cpp)
target_link_libraries(fuzz_replay PRIVATE hlpm_scene hlpm_warnings)
add_test(NAME "fuzz corpus replays through the scene loader" COMMAND fuzz_replay
  --expected ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/expected.txt ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties("fuzz corpus replays through the scene loader" PROPERTIES TIMEOUT ${HLPM_TEST_TIMEOUT})
