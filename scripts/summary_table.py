#!/usr/bin/env python3
"""Prints the table of make reproduce from the runs' summary.json files."""
import json
import os
import sys


def cell(v, fmt):
    return "-" if v is None else fmt.format(v)


def main(dirs):
    cols = ["run", "initiation_ms", "cut_through_ms", "force_drop_ms", "mean_speed_m/s", "roughness_cm",
            "microcracks", "broken", "wall_s"]
    print("".join(c.ljust(16) if i else c.ljust(30) for i, c in enumerate(cols)))
    for d in dirs:
        with open(f"{d}/summary.json") as f:
            s = json.load(f)
        row = [s["scene"], cell(s["crack_initiation_time_ms"], "{:.3f}"), cell(s["cut_through_time_ms"], "{:.3f}"),
               cell(s.get("grip_force_drop_time_ms"), "{:.3f}"), cell(s["mean_crack_speed_m_per_s"], "{:.0f}"),
               cell(s["roughness_cm"], "{:.3f}"), str(s["microcracks_max"]), str(s["broken_bonds"]),
               cell(s["wall_time_s"], "{:.1f}")]
        print("".join(c.ljust(16) if i else c.ljust(30) for i, c in enumerate(row)))
    print()
    for d in dirs:
        names = sorted(os.listdir(d))
        shown = [n + ("/" if os.path.isdir(os.path.join(d, n)) else "") for n in names]
        print(f"{d}/: " + ", ".join(shown))


if __name__ == "__main__":
    main(sys.argv[1:])
