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
set -euo pipefail
hlpm=${1:-build/hlpm}
mkdir -p out/study
start=$(date +%s)
"$hlpm" study notched_plate_brittle --out out/study/notched_plate_brittle --force --end-ms 1.9 --crack-join neighbours
plate=$(date +%s)
"$hlpm" study beam_bare --out out/study/beam_bare --force --dt-fractions 0.8,0.4,0.2,0.1 --refine 1,2
end=$(date +%s)
echo "make study: plate $((plate - start)) s, beam $((end - plate)) s, $((end - start)) s in all"
echo "tables: out/study/notched_plate_brittle/study.md out/study/beam_bare/study.md"
