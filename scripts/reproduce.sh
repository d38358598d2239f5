#!/usr/bin/env bash
# Runs every paper experiment into out/ and prints where the results are.
set -euo pipefail
hlpm=${1:-build/hlpm}
experiments=(notched_plate_ductile notched_plate_intermediate notched_plate_brittle)
for e in "${experiments[@]}"; do
  "$hlpm" run "$e" --out "out/$e" --force
done
python3 scripts/summary_table.py "${experiments[@]/#/out/}"
