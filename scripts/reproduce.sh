#!/usr/bin/env bash
# Runs every paper experiment into out/ and prints where the results are.
set -euo pipefail
hlpm=${1:-build/hlpm}
start=$(date +%s.%N)
experiments=(notched_plate_ductile notched_plate_intermediate notched_plate_brittle)
# Frames every 0.02 ms of simulated time (the paper's figure times, 7.08, 3.66, 2.58 ms and
# 0.06 ms later, fall on them) and a video of each run; the brittle plate also gets the
# crack-tip close-up alone for its figure. Frames at the MP4's size (docs/performance.md:
# 1080p frames take 1.7 times the time and disk).
size=(--frame-size 1280x720)
frames=(--frames-every 0.02 --video "${size[@]}")
for e in "${experiments[@]}"; do
  extra=()
  [ "$e" = notched_plate_brittle ] && extra=(--closeup-frames)
  "$hlpm" run "$e" --out "out/$e" --force "${frames[@]}" "${extra[@]}"
done
python3 scripts/summary_table.py "${experiments[@]/#/out/}"
# The beams (docs/model.md 6.2-6.3): bare, retrofitted on top and at the bottom, and the nu = 0.2 variant.
beams=(beam_bare beam_retrofit_top beam_retrofit_bottom beam_bare_nu020)
for e in "${beams[@]}"; do
  "$hlpm" run "$e" --out "out/$e" --force --frames-every 0.1 --video "${size[@]}"
done
python3 scripts/beam_table.py "${beams[@]/#/out/}"
# Paper-figure frames into out/figures/ (scripts/figures.py says which frame is which;
# `python3 scripts/figures.py --docs` also rewrites docs/figures/ and docs/figures.md).
python3 scripts/figures.py out "${experiments[@]}" "${beams[@]}"
# Plotted figures from the runs' CSVs: the plates' crack tip and speed, the beams' load curves.
mkdir -p out/figures
gnuplot -e "out='out'" scripts/figures.gp
echo "figures: out/figures/crack_tip_vs_time.png out/figures/load_displacement.png"
# What it cost: the wall time after the build, and the disk out/ takes.
echo "reproduce: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s for the runs, videos and figures; out/ holds $(du -sh out | cut -f1)"
