#!/usr/bin/env bash
# Regenerates tests/reference/<variant>/ from experiments/ci/<variant>.toml: every variant, or
# only those named after the binary (`make references VARIANTS="a b"`). Run deliberately after a
# change that is meant to move the results, and review the diff: the test suite only ever
# compares against these files, it never rewrites them.
set -euo pipefail
HLPM=${1:-build/hlpm}
shift $(( $# > 0 ? 1 : 0 ))
ROOT=$(cd "$(dirname "$0")/.." && pwd)
scenes=("$ROOT"/experiments/ci/*.toml)
if [ $# -gt 0 ]; then
  scenes=()
  for name in "$@"; do
    [ -f "$ROOT/experiments/ci/$name.toml" ] || { echo "references: no experiments/ci/$name.toml" >&2; exit 2; }
    scenes+=("$ROOT/experiments/ci/$name.toml")
  done
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .toml)
  "$HLPM" run "$scene" --out "$TMP/$name" --threads 2 --quiet
  dest="$ROOT/tests/reference/$name"
  rm -rf "$dest"
  mkdir -p "$dest/frames"
  # What `hlpm compare` reads, and the files it does not compare that the property tests
  # (tests/compare/) read as evidence independent of hlpm's summary: energy.csv's grip force,
  # the circles of holes.csv, the striker of indenter.csv, where cracks.csv's cracks start.
  for f in scene.toml summary.json crack_tip.csv load_displacement.csv energy.csv holes.csv indenter.csv cracks.csv; do
    if [ -f "$TMP/$name/$f" ]; then cp "$TMP/$name/$f" "$dest/"; fi
  done
  cp "$TMP/$name"/frames/frame_*.png "$TMP/$name/frames/frames.csv" "$dest/frames/"
  echo "references: $dest ($(ls "$dest/frames" | grep -c png) frames)"
done
du -sh "$ROOT/tests/reference"
