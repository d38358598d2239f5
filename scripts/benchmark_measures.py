#!/usr/bin/env python3
"""The dynamic fracture benchmarks' measures from a run directory (docs/validation.md).

  benchmark_measures.py branching RUN_DIR   where and when the crack branches, its speeds
  benchmark_measures.py angle RUN_DIR       the crack angle at each notch tip

Reads RUN_DIR/scene.toml (the spacing r0 and the notches), RUN_DIR/breaks.csv (the scene needs
output.breaks = true) and RUN_DIR/summary.json (the lattice's Rayleigh speed); prints one JSON
object. Standard library only.
"""
import csv
import json
import math
import sys
import tomllib
from pathlib import Path


def read_run(run_dir):
    run_dir = Path(run_dir)
    scene = tomllib.loads((run_dir / "scene.toml").read_text())
    with open(run_dir / "breaks.csv", newline="") as f:
        breaks = [(float(r["time_ms"]), float(r["x_cm"]), float(r["y_cm"])) for r in csv.DictReader(f)]
    summary = json.loads((run_dir / "summary.json").read_text())
    return scene, breaks, summary


def notch_tips(scene):
    """Each notch's tip (x, y) in cm, as the scene places it (docs/scenes.md)."""
    r0 = scene["lattice"]["spacing_cm"]
    tips = []
    for n in scene.get("notch", []):
        if "above_row" in n:
            tips.append((n["x_cm"][1], (n["above_row"] + 0.5) * r0 * math.sqrt(3) / 2))
        else:
            tips.append(tuple(n["to_cm"]))
    return tips


def clusters(values, gap):
    """Groups of sorted values whose neighbours lie within gap; their sizes and means."""
    out = []
    for v in sorted(values):
        if out and v - out[-1][-1] <= gap:
            out[-1].append(v)
        else:
            out.append([v])
    return out


def front(points):
    """The running maximum of s over time: the crack front's advance, (t, s) at each new maximum."""
    out, best = [], -math.inf
    for t, s in sorted(points):
        if s > best:
            best = s
            out.append((t, s))
    return out


def branching(scene, breaks, summary, bin_r0=2.0, gap_r0=4.0, persist=4, window_cm=1.0):
    """Columns of width bin_r0 r0 ahead of the notch tip; in each, the crack's strands are the
    clusters (at least 2 broken bonds, gaps above gap_r0 r0 apart) of broken bonds' y. The crack
    branches at the first column from which at least two strands persist over `persist` columns;
    each later rise in the number of strands that persists as long is another branching."""
    r0 = scene["lattice"]["spacing_cm"]
    tip_x, tip_y = notch_tips(scene)[0]
    width = bin_r0 * r0
    columns = {}
    for t, x, y in breaks:
        if x >= tip_x - r0:
            columns.setdefault(int(math.floor((x - tip_x) / width)), []).append((t, y))
    last = max(columns) if columns else -1
    strands = []
    for c in range(0, last + 1):
        found = [g for g in clusters([y for _, y in columns.get(c, [])], gap_r0 * r0) if len(g) >= 2]
        strands.append(len(found))
    events, level = [], 1
    for c in range(len(strands)):
        run = strands[c : c + persist]
        if len(run) == persist and min(run) > level:
            events.append(c)
            level = min(run)
    rayleigh = summary.get("rayleigh_speed_m_per_s")
    out = {
        "r0_cm": r0,
        "notch_tip_cm": [tip_x, tip_y],
        "column_width_cm": width,
        "strands_per_column": strands,
        "branchings": len(events),
        "rayleigh_speed_m_per_s": rayleigh,
    }
    crack = [(t, x, y) for t, x, y in breaks if x >= tip_x - r0]
    if not crack:
        return out
    out["initiation_time_ms"] = min(t for t, _, _ in crack)
    if not events:
        return out
    x_b = tip_x + events[0] * width
    in_column = columns[events[0]]
    t_b = min(t for t, _ in in_column)
    # The branch point: where the crack's single strand last was, on its y.
    single = [y for t, y in columns.get(events[0] - 1, [])] or [y for _, y in in_column]
    y_b = sum(single) / len(single)
    out.update({"branch_x_cm": x_b, "branch_y_cm": y_b, "branch_time_ms": t_b,
                "branch_distance_from_tip_cm": x_b - tip_x,
                "later_branchings_x_cm": [tip_x + c * width for c in events[1:]]})
    # Before: the mean speed from initiation to the branch point. After: the farthest broken
    # bond's distance from the branch point against time, its mean over the next window_cm.
    out["speed_before_m_per_s"] = (x_b - tip_x) / (t_b - out["initiation_time_ms"]) * 10  # cm/ms -> m/s
    after = front([(t, math.hypot(x - x_b, y - y_b)) for t, x, y in crack if x > x_b and t >= t_b])
    reached = [p for p in after if p[1] >= window_cm]
    out["speed_after_m_per_s"] = window_cm / (reached[0][0] - t_b) * 10 if reached else None
    if rayleigh:
        for key in ("speed_before", "speed_after"):
            v = out[key + "_m_per_s"]
            out[key + "_over_c_R"] = v / rayleigh if v is not None else None
    return out


def angles(scene, breaks, summary, inner_r0=2.0, length_cm=2.0):
    """At each notch tip, the direction of the broken bonds within length_cm of it (beyond
    inner_r0 r0, outside the tip's own damage), fitted through the tip: the principal axis of
    their offsets, pointing along their mean offset. The angle is between it and the notch's
    direction (+x), 0 to 180 degrees, with the side in y it turns to."""
    r0 = scene["lattice"]["spacing_cm"]
    tips = notch_tips(scene)
    out = {"r0_cm": r0, "fit_length_cm": length_cm, "tips": []}
    for tip_x, tip_y in tips:
        near = [(x - tip_x, y - tip_y) for _, x, y in breaks
                if inner_r0 * r0 <= math.hypot(x - tip_x, y - tip_y) <= length_cm]
        entry = {"tip_cm": [tip_x, tip_y], "bonds": len(near)}
        if len(near) >= 3:
            sxx = sum(dx * dx for dx, _ in near)
            syy = sum(dy * dy for _, dy in near)
            sxy = sum(dx * dy for dx, dy in near)
            theta = 0.5 * math.atan2(2 * sxy, sxx - syy)  # the principal axis through the tip
            dx, dy = math.cos(theta), math.sin(theta)
            # Oriented from the tip towards the bonds: along their mean offset.
            if dx * sum(p for p, _ in near) + dy * sum(q for _, q in near) < 0:
                dx, dy = -dx, -dy
            entry["angle_deg"] = math.degrees(math.atan2(abs(dy), dx))
            entry["toward"] = "+y" if dy > 0 else "-y"
        out["tips"].append(entry)
    found = [e["angle_deg"] for e in out["tips"] if "angle_deg" in e]
    if found:
        out["mean_angle_deg"] = sum(found) / len(found)
    return out


def main(argv):
    if len(argv) != 3 or argv[1] not in ("branching", "angle"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        scene, breaks, summary = read_run(argv[2])
    except (OSError, KeyError, ValueError) as e:
        print(f"benchmark_measures: {argv[2]}: {e}", file=sys.stderr)
        return 2
    measure = branching if argv[1] == "branching" else angles
    print(json.dumps(measure(scene, breaks, summary), indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
