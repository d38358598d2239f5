#!/usr/bin/env bash
# make bench: builds and runs the benchmarks into out/bench/.
set -euo pipefail
build=${1:-build}
cmake --build "$build" --target hlpm_bench -j "$(nproc)" >/dev/null
mkdir -p out/bench
"$build/bench/hlpm_bench" out/bench/bench.csv
