#!/usr/bin/env bash
# make fuzz: builds the scene loader's libFuzzer target with clang and runs it for a bounded
# time (FUZZ_SECONDS, default 600) on a corpus seeded from experiments/ and tests/fuzz/corpus/.
# A finding (out/fuzz/crashes/) goes, once fixed, into tests/fuzz/corpus/: CTest replays that
# directory through the same target on every make test.
set -euo pipefail
seconds=${FUZZ_SECONDS:-600}
build=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHLPM_FUZZ=ON -DBUILD_TESTING=OFF >/dev/null
cmake --build "$build" --target fuzz_scene -j "$(nproc)"
corpus=out/fuzz/corpus
mkdir -p "$corpus" out/fuzz/crashes
cp -n experiments/*.toml tests/data/*.toml tests/fuzz/corpus/* "$corpus"/ 2>/dev/null || true
# -timeout is wall-clock time: 60 s, because on a busy shared machine a unit that takes 0.25 s
# alone was seen to take over 10 s; a real hang still ends the run.
"$build/fuzz_scene" "$corpus" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 \
  -artifact_prefix=out/fuzz/crashes/ -print_final_stats=1 2>&1 | tee out/fuzz/fuzz.log | tail -20
