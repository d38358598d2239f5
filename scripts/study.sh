#!/usr/bin/env bash
# make study: the accuracy/cost study of the brittle plate and the bare beam into out/study/.
# Each study's grid: r0, r0/2, r0/4 at the scene's step fraction (0.9) for the plate, r0 and r0/2
# for the beam, and step fractions of the stable limit at the scene's r0: 0.8, 0.4, 0.2, 0.1,
# 0.05 for the plate, 0.8, 0.4, 0.2, 0.1 for the beam. The beam's contact makes a particle-step
# 3 to 4 times dearer: its 0.05 would add 7e9 particle-steps (about 3 minutes), its r0/4
# (119,000 particles, 2.5e10 particle-steps) about 35 minutes on this machine. The windows:
#   plate: 1.9 ms: initiation (about 1.6 ms) and the crack running across the strip, with
#          crack.join = "neighbours" so that the tip follows the crack across its row steps
#   beam:  the scene's 10 ms, past its first break on the rollers (about 8.6 ms)
# Each study runs its runs STUDY_JOBS at a time (default 2), the largest first, each on the
# cores divided among them; the results are the same for any count.
set -euo pipefail
hlpm=${1:-build/hlpm}
jobs=${STUDY_JOBS:-2}
mkdir -p out/study
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
start=$(now)
"$hlpm" study notched_plate_brittle --out out/study/notched_plate_brittle --force --jobs "$jobs" --end-ms 1.9 \
  --crack-join neighbours
plate=$(since "$start")
beam_start=$(now)
"$hlpm" study beam_bare --out out/study/beam_bare --force --jobs "$jobs" --dt-fractions 0.8,0.4,0.2,0.1 --refine 1,2
echo "make study: plate $plate s, beam $(since "$beam_start") s, $(since "$start") s in all ($jobs runs at a time)"
echo "tables: out/study/notched_plate_brittle/study.md out/study/beam_bare/study.md"
