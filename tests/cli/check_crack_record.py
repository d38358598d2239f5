#!/usr/bin/python3
"""Checks a plate run's crack record against the broken bonds, without hlpm's tracker.

Usage: check_crack_record.py RUN_DIR [--tolerance-r0 2] [--force-drop-ms 0.1]

From RUN_DIR/snapshots.h5 (/connectivity/bonds, /observables/bond_break_time, the positions of
the first snapshot as the reference configuration) it rebuilds, at the time of every row of
crack_tip.csv, the crack as the frames show it: the damaged particles (those that lost a bond,
to a break or to the notch) that are connected to the notch through damaged nearest
neighbours, and the farthest midpoint (largest x) of a broken or cut bond among them. The
tip of crack_tip.csv must lie within --tolerance-r0 spacings of it at every row: a record
that stops at a row step of the crack lags behind it; one that takes a crack that has not
met the main one (such as the cracks from the grips' far corners) runs ahead of it.
It also checks that the main crack's cut-through (summary.json) comes within --force-drop-ms
of the grip force's drop below 10% of its peak, the physical sign that the strip is cut: the
first sample of RUN_DIR/energy.csv after the first break (bond_break_time) whose grip_force_N
is below 10% of the run's largest. A cut-through without a drop, or a drop without a
cut-through, fails.
The notch's bonds are those the lattice would have (neighbours one spacing apart) and the
body lacks. Exit 0 when all checks pass; otherwise each failure is printed and the exit is 1.
"""
import csv
import json
import math
import sys
from pathlib import Path

import h5py
import numpy as np


def parse(argv):
    run, tol, drop = None, 2.0, 0.1
    it = iter(argv)
    for a in it:
        if a == "--tolerance-r0":
            tol = float(next(it))
        elif a == "--force-drop-ms":
            drop = float(next(it))
        else:
            run = Path(a)
    if run is None:
        sys.exit(__doc__)
    return run, tol, drop


class UnionFind:
    def __init__(self, n):
        self.parent = list(range(n))
        self.far = [-math.inf] * n  # farthest bond midpoint x of each set, at its root

    def find(self, a):
        p = self.parent
        while p[a] != a:
            p[a] = p[p[a]]
            a = p[a]
        return a

    def unite(self, a, b):
        a, b = self.find(a), self.find(b)
        if a != b:
            self.parent[b] = a
            self.far[a] = max(self.far[a], self.far[b])
        return a


def grip_force_drop(energy_csv, first_break_ms):
    """The first sample time after the first break at which energy.csv's grip force is below
    10% of its peak over the run, or None (never, or no break)."""
    with open(energy_csv, newline="") as fh:
        rows = [(float(r["time_ms"]), float(r["grip_force_N"])) for r in csv.DictReader(fh)]
    peak = max(f for _, f in rows)
    if first_break_ms is None or not peak > 0:
        return None
    return next((t for t, f in rows if t >= first_break_ms and f < 0.1 * peak), None)


def main(argv):
    run, tol_r0, drop_ms = parse(argv)
    f = h5py.File(run / "snapshots.h5", "r")
    r0 = float(f["parameters"].attrs["spacing_cm"])
    ref = f["particles/body/position/value"][0]
    bonds = f["connectivity/bonds"][:].astype(np.int64)
    # bond_break_time holds every break up to the end of the run; a row of crack_tip.csv at time
    # t holds the breaks of the steps before it.
    t_break = f["observables/bond_break_time"][:] * 1e3
    ids = f["particles/body/id"][:]
    index_of = {int(g): k for k, g in enumerate(ids)}
    bonds = np.vectorize(index_of.get)(bonds)
    n = ref.shape[0]

    # Nearest neighbours in the reference configuration, by a grid of cells one spacing wide.
    cells = {}
    for k, (x, y) in enumerate(ref):
        cells.setdefault((math.floor(x / r0), math.floor(y / r0)), []).append(k)
    neighbours = [[] for _ in range(n)]
    for (cx, cy), members in cells.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for b in cells.get((cx + dx, cy + dy), []):
                    for a in members:
                        if a < b and abs(math.dist(ref[a], ref[b]) - r0) < 1e-3 * r0:
                            neighbours[a].append(b)
                            neighbours[b].append(a)
    bonded = {(min(a, b), max(a, b)) for a, b in bonds}
    cut = [(a, b) for a in range(n) for b in neighbours[a] if a < b and (a, b) not in bonded]
    if not cut:
        print(f"{run}: no notch (no missing bond); this check is for notched plates")
        return 1

    uf = UnionFind(n)
    damaged = np.zeros(n, bool)

    def lose(a, b):
        for p in (a, b):
            if not damaged[p]:
                damaged[p] = True
                for q in neighbours[p]:
                    if damaged[q]:
                        uf.unite(p, q)
        root = uf.unite(a, b)
        uf.far[root] = max(uf.far[root], 0.5 * (ref[a][0] + ref[b][0]))

    for a, b in cut:
        lose(a, b)
    notch_particle = cut[0][0]

    order = [k for k in np.argsort(t_break, kind="stable") if not math.isnan(t_break[k])]
    errors = []
    worst = None
    rows = 0
    i = 0
    with open(run / "crack_tip.csv", newline="") as fh:
        for row in csv.DictReader(fh):
            t = float(row["time_ms"])
            while i < len(order) and t_break[order[i]] <= t * (1 + 1e-12):
                a, b = bonds[order[i]]
                lose(int(a), int(b))
                i += 1
            if row["tip_x_cm"] == "":
                errors.append(f"t = {t} ms: no tip in crack_tip.csv, although the notch is a crack")
                continue
            far = uf.far[uf.find(notch_particle)]
            gap = float(row["tip_x_cm"]) - far
            rows += 1
            if worst is None or abs(gap) > abs(worst[0]):
                worst = (gap, t, float(row["tip_x_cm"]), far)
            if abs(gap) > tol_r0 * r0 + 1e-9:
                errors.append(f"t = {t:.4f} ms: tip x = {float(row['tip_x_cm']):.2f} cm, the crack connected to "
                              f"the notch through damaged particles reaches x = {far:.2f} cm")

    cut_through = json.loads((run / "summary.json").read_text()).get("cut_through_time_ms")
    first_break = float(np.nanmin(t_break)) if np.isfinite(t_break).any() else None
    drop = grip_force_drop(run / "energy.csv", first_break)
    if drop is None and cut_through is not None:
        errors.append(f"cut-through at {cut_through} ms, but the grip force never fell below 10% of its peak")
    elif drop is not None and (cut_through is None or abs(cut_through - drop) > drop_ms):
        errors.append(f"cut-through at {cut_through} ms, but the grip force fell below 10% of its peak at {drop} ms")

    if worst is not None:
        print(f"{run.name}: {rows} rows; largest tip - crack reach: {worst[0]:+.2f} cm at t = {worst[1]:.4f} ms "
              f"(tip {worst[2]:.2f}, reach {worst[3]:.2f}); cut-through {cut_through} ms, grip force drop {drop} ms")
    for e in errors[:20]:
        print("FAIL " + e)
    if len(errors) > 20:
        print(f"FAIL ... and {len(errors) - 20} more")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
