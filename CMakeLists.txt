cmake_minimum_required(VERSION 3.20)
project(hlpm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HLPM_WERROR "Treat warnings as errors (CI)" OFF)
option(HLPM_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(HLPM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HLPM_FUZZ "Build the libFuzzer target of the scene loader (needs clang)" OFF)
option(HLPM_VECTOR_REPORT "Print the compiler's vectorisation report for the bond kernels" OFF)
option(HLPM_BENCH "Build the benchmarks (make bench)" ON)

# Warnings for every target of the project.
add_library(hlpm_warnings INTERFACE)
target_compile_options(hlpm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${HLPM_WERROR}>:-Werror>)

# Floating point: no errno from sqrt (lets the bond loop vectorise) and no contraction into
# FMA, so the vectorised and scalar paths of a loop round identically and a run is bitwise the
# same whatever the thread count or the vector width the compiler picked.
add_library(hlpm_fp INTERFACE)
target_compile_options(hlpm_fp INTERFACE -fno-math-errno -ffp-contract=off
  $<$<BOOL:${HLPM_NATIVE}>:-march=native>)

if(HLPM_FUZZ)
  # Coverage for everything the loader reaches; the fuzzer's own main links only into the target.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HLPM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED)

add_subdirectory(src)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

if(HLPM_FUZZ)
  add_executable(fuzz_scene tests/fuzz/fuzz_scene.cpp)
  target_link_libraries(fuzz_scene PRIVATE hlpm_scene)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HLPM_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
