#!/usr/bin/env python3
"""The ductility map's tables from the two sweeps of scripts/map.sh: per (scatter, rate, p) the
necking strain of LJ (p, 2p) and the mean and sd over seeds of each metric; map_*.dat for
scripts/map.gp and map.md."""
import csv
import math
import statistics
import sys
from pathlib import Path

METRICS = [
    ("crack_initiation_time_ms", "initiation time (ms)"),
    ("mean_crack_speed_m_per_s", "mean tip speed (m/s)"),
    ("mean_speed_over_rayleigh", "tip speed / Rayleigh speed"),
    ("roughness_cm", "roughness (cm)"),
    ("microcracks_max", "microcracks (max)"),
]


def necking_strain(p, q):
    # docs/model.md 3.1: dF/dr = 0 at rd = r0 ((q + 1)/(p + 1))^(1/(q - p)).
    return ((q + 1) / (p + 1)) ** (1 / (q - p)) - 1


def main(out):
    out = Path(out)
    groups = {}
    for kind in ("plain", "scatter"):
        with open(out / kind / "sweep.csv", newline="") as f:
            for row in csv.DictReader(f):
                p, q = float(row["material.m.p"]), float(row["material.m.q"])
                rate = float(row["grip.top.velocity_cm_s[1]"])
                g = groups.setdefault((kind, rate, p), {"eps": necking_strain(p, q), "rows": []})
                g["rows"].append(row)
    md = ["# Ductility map", "", "Mean (sd over seeds; 3 seeds with scatter) of each metric; empty where no",
          "run had it. Status: completed runs / runs.", "",
          "| scatter | rate (cm/s) | p | necking strain | runs | " + " | ".join(m for m, _ in METRICS) + " |",
          "|---|---|---|---|---|" + "---|" * len(METRICS)]
    for (kind, rate) in sorted({(k, r) for k, r, _ in groups}):
        lines = ["# necking_strain p " + " ".join(f"{m}_mean {m}_sd {m}_n" for m, _ in METRICS)]
        for p in sorted(p for k, r, p in groups if k == kind and r == rate):
            g = groups[(kind, rate, p)]
            cells, mdcells = [], []
            done = [r for r in g["rows"] if r["status"] == "completed"]
            for m, _ in METRICS:
                vals = [float(r[m]) for r in done if r[m] != ""]
                mean = statistics.fmean(vals) if vals else math.nan
                sd = statistics.stdev(vals) if len(vals) > 1 else 0.0
                cells += [f"{mean:.6g}", f"{sd:.6g}", str(len(vals))]
                mdcells.append(f"{mean:.4g}" + (f" ({sd:.2g})" if len(vals) > 1 else "") if vals else "")
            lines.append(f"{g['eps']:.6g} {p:g} " + " ".join(cells))
            md.append(f"| {kind} | {rate:g} | {p:g} | {g['eps']:.4f} | {len(done)}/{len(g['rows'])} | "
                      + " | ".join(mdcells) + " |")
        (out / f"map_{kind}_{rate:g}.dat").write_text("\n".join(lines) + "\n")
    (out / "map.md").write_text("\n".join(md) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/map")
