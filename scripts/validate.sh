#!/usr/bin/env bash
# The dynamic fracture benchmarks (docs/validation.md) at their full size: the branching plate
# at two spacings and three tractions, Kalthoff-Winkler at two spacings. Writes
# out/validation/<run>/ (the run, its measures.json), out/validation/*.png (crack paths and
# speeds) and out/validation/validation.md (the measured table). Not part of make test.
set -euo pipefail
hlpm=${1:-build/hlpm}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
out=out/validation
mkdir -p "$out/scenes"

# variant NAME BASE SED...: experiments/BASE.toml with the substitutions, named NAME.
variant() {
  local name=$1 base=$2
  shift 2
  local args=(-e "0,/^name = /s|^name = .*|name = \"$name\"|")
  for s in "$@"; do args+=(-e "$s"); done
  sed "${args[@]}" "$ROOT/experiments/$base.toml" >"$out/scenes/$name.toml"
}
variant branching_r0.05_2MPa branching_glass
variant branching_r0.025_2MPa branching_glass 's|^spacing_cm = 0.05 |spacing_cm = 0.025 |' \
  's|^rows = \[0, 92\]|rows = [0, 184]|' 's|^above_row = 46|above_row = 92|' 's|^x_cm = \[0.0, 10.025\]|x_cm = [0.0, 10.0125]|'
variant branching_r0.05_4MPa branching_glass 's|^traction_MPa = \[0.0, \(-\{0,1\}\)2.0\]|traction_MPa = [0.0, \14.0]|'
variant branching_r0.05_12MPa branching_glass 's|^traction_MPa = \[0.0, \(-\{0,1\}\)2.0\]|traction_MPa = [0.0, \112.0]|'
variant kalthoff_r0.1 kalthoff_winkler
# r0 = 0.05 cm: rows 0 to 460 about row 230, the notches between rows 172|173 and 287|288.
variant kalthoff_r0.05 kalthoff_winkler 's|^spacing_cm = 0.1 |spacing_cm = 0.05 |' 's|^x_cm = \[0.0, 10.05\]|x_cm = [0.0, 10.025]|' \
  's|^rows = \[0, 230\]|rows = [0, 460]|' 's|^above_row = 86$|above_row = 172|' 's|^above_row = 143$|above_row = 287|' \
  's|^y_cm = \[7.5, 12.42\]|y_cm = [7.47, 12.44]|'

runs=(branching_r0.05_2MPa branching_r0.025_2MPa branching_r0.05_4MPa branching_r0.05_12MPa kalthoff_r0.1 kalthoff_r0.05)
for r in "${runs[@]}"; do
  "$hlpm" run "$out/scenes/$r.toml" --out "$out/$r" --force --quiet
  kind=branching
  [[ $r == kalthoff* ]] && kind=angle
  python3 "$ROOT/scripts/benchmark_measures.py" "$kind" "$out/$r" >"$out/$r/measures.json"
  echo "validate: $out/$r ($(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$out/$r/summary.json") s)"
done
python3 "$ROOT/scripts/validation_table.py" "$out" "${runs[@]}" >"$out/validation.md"

# The crack paths (broken bonds) on the whole plate, and the main crack's speed against time.
for r in "${runs[@]}"; do
  height=4
  [[ $r == kalthoff* ]] && height=20
  gnuplot -e "set terminal png size 1000,600 noenhanced; set output '$out/${r}_path.png'; set datafile separator ',';
    set size ratio -1; set xrange [0:10]; set yrange [0:$height]; set xlabel 'x (cm)'; set ylabel 'y (cm)';
    set title '$r: broken bonds'; plot '$out/$r/breaks.csv' skip 1 using 2:3 with dots lc rgb 'black' notitle"
done
gnuplot -e "set terminal png size 900,500 noenhanced; set output '$out/branching_speed.png'; set datafile separator ',';
  set xlabel 'time (us)'; set ylabel 'main crack speed (m/s)'; set key top left;
  plot for [r in 'branching_r0.05_2MPa branching_r0.025_2MPa branching_r0.05_4MPa branching_r0.05_12MPa']
    '$out/'.r.'/crack_tip.csv' skip 1 using (\$1*1000):6 with lines title r,
    $(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['rayleigh_speed_m_per_s'])" "$out/branching_r0.05_2MPa/summary.json") \
    with lines dt 2 lc rgb 'black' title 'c_R of the lattice'"
echo "validate: $out/validation.md"
