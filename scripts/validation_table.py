#!/usr/bin/env python3
"""The measured table of docs/validation.md from make validate's runs:
validation_table.py OUT RUN... (each OUT/RUN holds summary.json and measures.json)."""
import json
import sys
from pathlib import Path


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def main(argv):
    out = Path(argv[1])
    branching, impact = [], []
    for run in argv[2:]:
        s = json.loads((out / run / "summary.json").read_text())
        m = json.loads((out / run / "measures.json").read_text())
        (impact if "tips" in m else branching).append((run, s, m))
    print("| run | r0 (cm) | particles | wall (s) | c_R (m/s) | initiation (us) | branches at x (cm) | at (us) | "
          "branchings | speed before (m/s, /c_R) | speed after (m/s, /c_R) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for run, s, m in branching:
        us = lambda ms: None if ms is None else ms * 1e3
        print(f"| {run} | {m['r0_cm']} | {s['particles']} | {fmt(s['wall_time_s'])} | {fmt(m['rayleigh_speed_m_per_s'], 4)} | "
              f"{fmt(us(m.get('initiation_time_ms')))} | {fmt(m.get('branch_x_cm'))} | {fmt(us(m.get('branch_time_ms')))} | "
              f"{m['branchings']} | {fmt(m.get('speed_before_m_per_s'))}, {fmt(m.get('speed_before_over_c_R'), 2)} | "
              f"{fmt(m.get('speed_after_m_per_s'))}, {fmt(m.get('speed_after_over_c_R'), 2)} |")
    print()
    print("| run | r0 (cm) | particles | wall (s) | fit length (cm) | angle at each tip (deg) | mean (deg) |")
    print("|---|---|---|---|---|---|---|")
    for run, s, m in impact:
        angles = ", ".join(f"{fmt(t.get('angle_deg'))} ({t.get('toward', '-')})" for t in m["tips"])
        print(f"| {run} | {m['r0_cm']} | {s['particles']} | {fmt(s['wall_time_s'])} | {m['fit_length_cm']} | {angles} | "
              f"{fmt(m.get('mean_angle_deg'))} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
