# make bench: micro benchmarks (Google Benchmark: Debian's libbenchmark-dev) and whole runs timed
# by wall clock, into out/bench/bench.csv.
find_package(benchmark REQUIRED)
add_executable(hlpm_bench bench_main.cpp)
target_link_libraries(hlpm_bench PRIVATE hlpm_io hlpm_scene hlpm_render benchmark::benchmark hlpm_warnings hlpm_fp)
target_compile_definitions(hlpm_bench PRIVATE HLPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
