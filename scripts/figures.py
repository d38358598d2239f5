#!/usr/bin/env python3
"""Copies the paper-figure frames of finished runs into out/figures/.

Usage: figures.py OUT_DIR EXPERIMENT...   (each run in OUT_DIR/EXPERIMENT, with frames/)

Frames are picked from each run's frames/frames.csv by what the crack did, not by frame
number, so the choice survives a change of frame interval.
"""
import csv
import shutil
import sys
from pathlib import Path


def first_with_breaks(rows):
    """Crack formation: the first frame with a broken bond."""
    return next((r for r in rows if int(r["broken_bonds"]) > 0), rows[-1])


def half_broken(rows):
    """Propagation: the first frame with half of the run's final broken bonds."""
    final = int(rows[-1]["broken_bonds"])
    return next((r for r in rows if int(r["broken_bonds"]) >= final / 2), rows[-1])


def last(rows):
    """The final pattern."""
    return rows[-1]


def at_time(ms):
    """The frame nearest a simulated time, e.g. the paper's beam at 5.6 ms."""
    return lambda rows: min(rows, key=lambda r: abs(float(r["time_ms"]) - ms))


PLATE = [("1_formation", first_with_breaks, "frame"),
         ("2_propagation", half_broken, "frame"),
         ("3_final", last, "frame")]

# experiment -> [(figure name, frame picker, "frame" or "closeup")]. "closeup" needs the run
# made with --closeup-frames. The beams' figures go here, e.g.
#   "beam_bare": [("t5.6ms", at_time(5.6), "frame")],
FIGURES = {
    "notched_plate_ductile": PLATE,
    "notched_plate_intermediate": PLATE,
    "notched_plate_brittle": PLATE + [("4_tip_closeup_propagation", half_broken, "closeup")],
    # The paper shows the beams at t = 5.6 ms.
    "beam_bare": [("t5.6ms", at_time(5.6), "frame")],
    "beam_retrofit_top": [("t5.6ms", at_time(5.6), "frame")],
    "beam_retrofit_bottom": [("t5.6ms", at_time(5.6), "frame")],
    "beam_bare_nu020": [("t5.6ms", at_time(5.6), "frame")],
}


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out = Path(argv[1])
    dest = out / "figures"
    dest.mkdir(parents=True, exist_ok=True)
    for name in argv[2:]:
        frames = out / name / "frames"
        index = frames / "frames.csv"
        if not index.exists():
            print(f"figures: {name}: no frames (run it with --frames-every)", file=sys.stderr)
            continue
        with open(index, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            continue
        for label, pick, kind in FIGURES.get(name, PLATE):
            row = pick(rows)
            src = frames / row["file"].replace("frame_", kind + "_")
            if not src.exists():
                print(f"figures: {name}: {src} missing", file=sys.stderr)
                continue
            target = dest / f"{name}_{label}.png"
            shutil.copyfile(src, target)
            print(f"{target}  (t = {float(row['time_ms']):.3f} ms, {row['broken_bonds']} broken bonds)")


if __name__ == "__main__":
    main(sys.argv)
