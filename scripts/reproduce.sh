#!/usr/bin/env bash
# Runs every paper experiment into out/ and prints where the results are.
set -euo pipefail
hlpm=${1:-build/hlpm}
start=$(date +%s.%N)
experiments=(notched_plate_ductile notched_plate_intermediate notched_plate_brittle)
# The beams (docs/model.md 6.2-6.3): bare, retrofitted on top and at the bottom, and the nu = 0.2 variant.
beams=(beam_bare beam_retrofit_top beam_retrofit_bottom beam_bare_nu020)
# The systems the paper cites (docs/model.md 6.4-6.5): random holes in tension, the indenter.
systems=(plate_random_holes indenter_nylon66 indenter_vinyl_ester)
# Frames at the MP4's size and a video of each run. The plates' frames every 0.05 ms, the
# frames' default: scripts/figures.py shows the frames nearest the paper's figure times (7.08,
# 3.66, 2.58 ms, within 0.025 ms) and 0.06 ms after them. The beams' every 0.28 ms hold the
# paper's 5.6 ms. The brittle plate also gets the crack-tip close-up alone for its figure.
size=(--frame-size 1280x720)
declare -A flags=()
for e in "${experiments[@]}"; do flags[$e]="--frames-every 0.05"; done
flags[notched_plate_brittle]+=" --closeup-frames"
for e in "${beams[@]}"; do flags[$e]="--frames-every 0.28"; done
flags[plate_random_holes]="--frames-every 0.05"
flags[indenter_nylon66]="--frames-every 0.2"
flags[indenter_vinyl_ester]="--frames-every 0.2"

# Each run uses one core (lattices this small run on one thread, docs/performance.md), so they
# run $jobs at a time, the longest first so that the short ones fill in at the end. Each run's
# messages go to out/<run>.log and are printed whole when it ends, so runs never interleave.
jobs=${REPRODUCE_JOBS:-2}
order=(beam_bare_nu020 beam_retrofit_top beam_retrofit_bottom beam_bare notched_plate_ductile
       notched_plate_brittle notched_plate_intermediate indenter_nylon66 indenter_vinyl_ester plate_random_holes)
mkdir -p out
declare -A pid_of=()
failed=()
finish_one() {  # waits for any run, prints its log, records a failure
  local done_pid rc=0 e
  wait -n -p done_pid || rc=$?
  for e in "${!pid_of[@]}"; do
    if [ "${pid_of[$e]}" = "$done_pid" ]; then
      cat "out/$e.log"
      [ "$rc" -eq 0 ] || { echo "reproduce: $e failed (exit $rc), see out/$e.log" >&2; failed+=("$e"); }
      unset "pid_of[$e]"
      return
    fi
  done
}
# Stopped (Ctrl-C, SIGTERM): the runs still going stop too, each after its checkpoint.
trap 'for p in "${pid_of[@]}"; do kill -TERM "$p" 2>/dev/null || true; done; wait; exit 130' INT TERM
for e in "${order[@]}"; do
  while [ "${#pid_of[@]}" -ge "$jobs" ]; do finish_one; done
  # shellcheck disable=SC2086  # flags[$e] is a list of options
  "$hlpm" run "$e" --out "out/$e" --force ${flags[$e]} --video "${size[@]}" >"out/$e.log" 2>&1 &
  pid_of[$e]=$!
done
while [ "${#pid_of[@]}" -gt 0 ]; do finish_one; done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "reproduce: failed: ${failed[*]}" >&2
  exit 1
fi

python3 scripts/summary_table.py "${experiments[@]/#/out/}"
python3 scripts/beam_table.py "${beams[@]/#/out/}"
# Paper-figure frames into out/figures/ (scripts/figures.py says which frame is which;
# `python3 scripts/figures.py --docs` also rewrites docs/figures/ and docs/figures.md).
python3 scripts/figures.py out "${experiments[@]}" "${beams[@]}" "${systems[@]}"
# Plotted figures from the runs' CSVs: the plates' crack tip and speed, the beams' load curves.
mkdir -p out/figures
gnuplot -e "out='out'" scripts/figures.gp
echo "figures: out/figures/crack_tip_vs_time.png out/figures/load_displacement.png"
# What it cost: the wall time after the build, and the disk out/ takes.
echo "reproduce: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s for the runs, videos and figures; out/ holds $(du -sh out | cut -f1)"
