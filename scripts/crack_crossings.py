#!/usr/bin/env python3
"""Times the main crack's tip first passes given x positions, and the tip speed between them.

Usage: crack_crossings.py RUN_DIR [RUN_DIR ...] [--x 10,20,40,60] [--rayleigh M_PER_S] [--markdown]

Reads RUN_DIR/crack_tip.csv (and RUN_DIR/summary.json for the cut-through and grip-force-drop
times and, when present, rayleigh_speed_m_per_s). A crossing time is interpolated linearly
between the last sample before the tip reaches x and the first at or past it; where the tip
jumps across several positions between two samples, those crossings share that interval and
the speed between them says so by being large. Speeds are (x2 - x1) / (t2 - t1) in m/s, and,
given a Rayleigh wave speed (from --rayleigh or the summary), also as a fraction of it.
Python 3 standard library only.
"""
import csv
import json
import sys
from pathlib import Path


def crossings(rows, xs):
    out = {}
    prev = None
    for t, x in rows:
        for X in xs:
            if X in out or x < X:
                continue
            if prev is None or prev[1] >= X:
                out[X] = t
            else:
                t0, x0 = prev
                out[X] = t0 + (t - t0) * (X - x0) / (x - x0)
        prev = (t, x)
    return out


def read_tip(run):
    rows = []
    with open(Path(run) / "crack_tip.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["tip_x_cm"] != "":
                rows.append((float(r["time_ms"]), float(r["tip_x_cm"])))
    return rows


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def main(argv):
    xs = [10.0, 20.0, 40.0, 60.0]
    rayleigh = None
    markdown = False
    runs = []
    it = iter(argv)
    for a in it:
        if a == "--x":
            xs = [float(v) for v in next(it).split(",")]
        elif a == "--rayleigh":
            rayleigh = float(next(it))
        elif a == "--markdown":
            markdown = True
        else:
            runs.append(a)
    if not runs:
        print(__doc__, file=sys.stderr)
        return 2
    head = ["run"] + [f"t(x={x:g}) ms" for x in xs]
    head += [f"v {a:g}-{b:g} m/s" for a, b in zip(xs, xs[1:])]
    head += ["cut-through ms", "grip drop ms"]
    lines = []
    for run in runs:
        summary = {}
        sj = Path(run) / "summary.json"
        if sj.exists():
            summary = json.loads(sj.read_text())
        cr = rayleigh if rayleigh is not None else summary.get("rayleigh_speed_m_per_s")
        c = crossings(read_tip(run), xs)
        cells = [Path(run).name] + [fmt(c.get(x), ".3f") for x in xs]
        for a, b in zip(xs, xs[1:]):
            if a in c and b in c and c[b] > c[a]:
                v = (b - a) / (c[b] - c[a]) * 10.0  # cm/ms -> m/s
                cells.append(f"{v:.0f}" + (f" ({v / cr:.2f} cR)" if cr else ""))
            else:
                cells.append("-")
        cells += [fmt(summary.get("cut_through_time_ms"), ".3f"), fmt(summary.get("grip_force_drop_time_ms"), ".3f")]
        lines.append(cells)
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for cells in lines:
            print("| " + " | ".join(cells) + " |")
    else:
        w = [max(len(r[i]) for r in [head] + lines) for i in range(len(head))]
        for r in [head] + lines:
            print("  ".join(s.rjust(w[i]) for i, s in enumerate(r)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
