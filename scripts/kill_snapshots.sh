#!/usr/bin/env bash
# Kills (SIGKILL) a run that writes a snapshot at every sample at random moments, KILLS times,
# and reads every snapshot each killed snapshots.h5 counts, with h5py. Prints one line per bad
# file and a count at the end; exit 1 if any file was bad. A kill that comes before the file
# is made counts apart (there is nothing to read).
# Usage: scripts/kill_snapshots.sh [KILLS] [HLPM]   (default 100, build/hlpm)
set -uo pipefail
cd "$(dirname "$0")/.."
kills=${1:-100}
hlpm=$(realpath "${2:-build/hlpm}")
work=$(mktemp -d /tmp/hlpm-kill-XXXXXX)
trap 'rm -rf "$work"' EXIT
# The CI beam with angular springs and contact: every effect with a state of its own.
sed 's/poisson_ratio = 0.3333333333333333/poisson_ratio = 0.2/' experiments/ci/ci_beam_bare.toml > "$work/beam.toml"
cat > "$work/read.py" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
n = int(f["parameters"].attrs["complete_snapshots"])
body = f["particles/body"]
for g in ("position", "velocity", "fracture_density", "material"):
    for leaf in ("step", "time", "value"):
        assert body[g][leaf].shape[0] >= n, (g, leaf)
        body[g][leaf][:n]
for k in f["parameters"].keys():
    f["parameters"][k][()]
f["observables/bond_break_time"][()]
PY
bad=0 early=0
for i in $(seq 1 "$kills"); do
  rm -rf "$work/run"
  "$hlpm" run "$work/beam.toml" --out "$work/run" --quiet --threads 1 --snapshots-every 0.01 \
    --checkpoint-every 0.2 &
  pid=$!
  sleep "$(awk -v i="$i" 'BEGIN { srand(i); print 0.2 + rand() * 2.2 }')"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ ! -e "$work/run/snapshots.h5" ]; then early=$((early + 1)); continue; fi
  if ! out=$(/usr/bin/python3 "$work/read.py" "$work/run/snapshots.h5" 2>&1); then
    bad=$((bad + 1))
    echo "kill $i: $(echo "$out" | tail -1)"
  fi
done
echo "kills=$kills bad=$bad before_the_file=$early"
[ "$bad" -eq 0 ]
