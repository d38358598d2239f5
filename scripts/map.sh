#!/usr/bin/env bash
# make map: the ductility map. The (p, 2p) plates from p = 3 to 7 at three grip rates, without
# and with a small scatter of bond strength (3 seeds), as two hlpm sweeps; then initiation
# time, tip speed (and its fraction of the Rayleigh speed), roughness and microcracks against
# the necking strain (docs/results_ductility.md).
set -euo pipefail
hlpm=${1:-build/hlpm}
out=${MAP_OUT:-out/map}
jobs=${MAP_JOBS:-$(nproc)}
axes=(--set material.m.p=3,4,5,6,7 --with material.m.q=6,8,10,12,14
      --set 'grip.top.velocity_cm_s[1]=40,80,160' --with 'grip.bottom.velocity_cm_s[1]=-40,-80,-160')
mkdir -p "$out"
start=$(date +%s)
"$hlpm" sweep experiments/sweeps/plate_family.toml "${axes[@]}" --jobs "$jobs" --out "$out/plain"
"$hlpm" sweep experiments/sweeps/plate_family_scatter.toml "${axes[@]}" --seeds 3 --jobs "$jobs" --out "$out/scatter"
echo "hlpm map: both sweeps in $(( $(date +%s) - start )) s on $jobs job(s)"
python3 scripts/map.py "$out"
gnuplot -e "dir='$out'" scripts/map.gp
echo "hlpm map: $out/ductility_map.png, $out/map.md"
