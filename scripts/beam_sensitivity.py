#!/usr/bin/env python3
"""The beams' sensitivity table (docs/results_beams.md): each modelling choice the paper leaves
open (supports, load patch, lattice spacing, calibration, run length) changed one at a time
from the defaults, one run each, sequentially on one thread.

usage: scripts/beam_sensitivity.py [--hlpm build/hlpm] [--out out/beam_sensitivity] [--only NAME...]
Prints a Markdown table; each run's directory stays under --out.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

SPAN_END = 12.7
DEPTH_ROWS = 30  # rows of the beam (the layer adds 7)


def scene(case):
    """The scene text of one case: a dict of the choices (see DEFAULT)."""
    c = dict(DEFAULT)
    c.update(case)
    r0 = c["r0"]
    pitch = r0 * 3 ** 0.5 / 2
    beam_rows = round(1.256 / pitch)  # 29 pitches at r0 = 0.05 cm: 1.256 cm between outer rows
    layer_rows = round(0.30 / pitch)
    layer = c["layer"]
    lines = [f'name = "{c["name"]}"', f'description = "sensitivity case {c["name"]}"', "",
             "[lattice]", f"spacing_cm = {r0}", "",
             "[[material]]", 'name = "beam"', 'law = "linear_brittle"', "youngs_modulus_GPa = 3.0",
             "tensile_strength_MPa = 60.0", "density_g_cm3 = 1.2", "poisson_ratio = 0.3333333333333333",
             f'calibration = "{c["calibration"]}"', ""]
    if layer:
        lines += ["[[material]]", 'name = "layer"', 'law = "lennard_jones"', "p = 3", "q = 5",
                  "youngs_modulus_GPa = 15.457", "density_g_cm3 = 2.0", "poisson_ratio = 0.3333333333333333",
                  f'calibration = "{c["calibration"]}"', ""]
    if layer == "bottom":
        regions = [("layer", 0, layer_rows - 1), ("beam", layer_rows, layer_rows + beam_rows)]
    elif layer == "top":
        regions = [("beam", 0, beam_rows), ("layer", beam_rows + 1, beam_rows + layer_rows)]
    else:
        regions = [("beam", 0, beam_rows)]
    for m, a, b in regions:
        lines += ["[[region]]", f'material = "{m}"', f"x_cm = [0.0, {SPAN_END}]", f"rows = [{a}, {b}]", ""]
    kind, width = c["support"], c["support_width"]
    inset = c["support_inset"]
    for centre in (inset, SPAN_END - inset):
        lines += ["[[support]]", 'edge = "bottom"']
        if kind == "hold":
            lines += [f"x_cm = [{centre - width / 2:.6g}, {centre + width / 2:.6g}]"]
        elif kind == "roller":
            lines += ['kind = "roller"', f"center_x_cm = {centre:.6g}", f"radius_cm = {c['roller_radius']}"]
        else:
            lines += ['kind = "platen"', f"x_cm = [{centre - width / 2:.6g}, {centre + width / 2:.6g}]"]
        lines.append("")
    half = c["load_width"] / 2
    lines += ["[load]", 'edge = "top"', f"x_cm = [{6.35 - half:.6g}, {6.35 + half:.6g}]", "velocity_cm_s = [0.0, -50.0]"]
    if c["ramp_ms"] > 0:
        lines.append(f"ramp_ms = {c['ramp_ms']}")
    lines += ["", "[contact]", "enabled = true", "", "[time]", f"step_fraction = {c['step_fraction']}",
              f"max_compression = {0.1 if layer else 0.2}", f"end_ms = {c['end_ms']}", "",
              "[crack]", "direction = [0.0, 1.0]", "mouth_cm = [6.35, 0.0]", "",
              "[output]", "sample_interval_ms = 0.01", ""]
    return "\n".join(lines)


# The defaults the predefined scenes use (experiments/beam_*.toml).
DEFAULT = dict(name="default", r0=0.05, calibration="paper", layer=None, support="roller", support_width=0.2,
               support_inset=0.1, roller_radius=0.2, load_width=0.1, ramp_ms=0.0, end_ms=10.0, step_fraction=0.9)

CASES = [
    dict(name="roller_r0.2 (default)"),
    dict(name="hold_0.2 (old)", support="hold", support_width=0.2),
    dict(name="hold_0.6", support="hold", support_width=0.6, support_inset=0.3),
    dict(name="roller_r0.5", roller_radius=0.5),
    dict(name="platen_0.4", support="platen", support_width=0.4, support_inset=0.2),
    dict(name="roller_inset_1.2", support_inset=1.2),
    dict(name="top_layer", layer="top"),
    dict(name="bottom_layer", layer="bottom"),
    dict(name="load_0.3", load_width=0.3),
    dict(name="load_0.6", load_width=0.6),
    dict(name="r0_0.1", r0=0.1),
    dict(name="r0_0.035", r0=0.035),
    dict(name="lattice-exact", calibration="lattice-exact"),
    dict(name="ramp_0.5", ramp_ms=0.5),
    dict(name="dt_0.45", step_fraction=0.45),
    dict(name="top_layer_inset_1.2", layer="top", support_inset=1.2),
    dict(name="bottom_layer_inset_1.2", layer="bottom", support_inset=1.2),
]


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def at(rows, t_ms, key):
    """The value of key at the last sample at or before t_ms."""
    best = None
    for r in rows:
        if float(r["time_ms"]) <= t_ms + 1e-9:
            best = r
    return float(best[key]) if best else float("nan")


def place(x, y, depth):
    if x is None:
        return "none"
    if x < 1.5 or x > SPAN_END - 1.5:
        where = "support"
    elif abs(x - 6.35) < 1.0:
        where = "mid-span"
    else:
        where = "span"
    side = "bottom" if y < 0.25 * depth else ("top" if y > 0.75 * depth else "middle")
    return f"{where} {side} ({x:.2f}, {y:.2f})"


def summarise(case, d):
    c = dict(DEFAULT)
    c.update(case)
    s = json.load(open(f"{d}/summary.json"))
    ld = rows_of(f"{d}/load_displacement.csv")
    en = rows_of(f"{d}/energy.csv")
    depth = 1.256 + (0.3 if c["layer"] else 0.0)
    materials = [k[len("broken_bonds_"):] for k in ld[0] if k.startswith("broken_bonds_")]
    t = 5.6
    damage = {m: int(at(ld, t, "broken_bonds_" + m)) for m in materials}
    damage_end = {m: int(float(ld[-1]["broken_bonds_" + m])) for m in materials}
    out = dict(case=c["name"], status=s["status"],
               first_break_ms=s.get("first_break_time_ms"),
               first_break=place(s.get("first_break_x_cm"), s.get("first_break_y_cm"), depth),
               peak_N=s["peak_load_N"], peak_filtered_N=s.get("peak_load_filtered_N"),
               peak_filtered_ms=s.get("peak_load_filtered_time_ms"),
               damage_5_6=damage, interface_5_6=int(at(ld, t, "interface_broken_bonds")),
               damage_end=damage_end, interface_end=int(float(ld[-1]["interface_broken_bonds"])),
               entered_layer=s["crack_entered_layer"],
               midbottom_5_6_cm=at(ld, t, "midspan_bottom_deflection_cm"),
               midbottom_end_cm=float(ld[-1]["midspan_bottom_deflection_cm"]),
               load_5_6_cm=at(ld, t, "load_displacement_cm"),
               work_5_6_J=at(en, t, "external_work_J"), work_end_J=s["energy_absorbed_J"],
               end_ms=s["end_time_ms"], r0=c["r0"], wall_s=s["wall_time_s"],
               balance=s["max_energy_balance_error"])
    return out


def fmt(v, p=2):
    return "-" if v is None else f"{v:.{p}f}"


def table(results):
    head = ["case", "first break ms", "first break at (x, y cm)", "peak N (raw)", "peak N (filtered, at ms)",
            "broken at 5.6 ms", "interface at 5.6 / end", "broken at end", "crack in layer"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in results:
        dmg = " ".join(f"{k} {v}" for k, v in r["damage_5_6"].items())
        dmg_end = " ".join(f"{k} {v}" for k, v in r["damage_end"].items())
        row = [r["case"], fmt(r["first_break_ms"]), r["first_break"], fmt(r["peak_N"], 1),
               f"{fmt(r['peak_filtered_N'], 1)} ({fmt(r['peak_filtered_ms'])})", dmg,
               f"{r['interface_5_6']} / {r['interface_end']}", dmg_end, "yes" if r["entered_layer"] else "no"]
        print("| " + " | ".join(row) + " |")


def comparison(results):
    """The bare beam and the two retrofits side by side, at 5.6 ms and at the end."""
    by = {r["case"].split(" ")[0]: r for r in results}
    names = [n for n in ("roller_r0.2", "top_layer", "bottom_layer") if n in by]
    if len(names) < 2:
        return
    print()
    print("| quantity | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    def line(label, f):
        print(f"| {label} | " + " | ".join(f(by[n]) for n in names) + " |")
    line("mid-top (load) displacement at 5.6 ms, cm (prescribed)", lambda r: fmt(r["load_5_6_cm"], 3))
    line("mid-span bottom deflection at 5.6 ms, cm", lambda r: fmt(r["midbottom_5_6_cm"], 4))
    line("mid-span bottom deflection at the end, cm", lambda r: fmt(r["midbottom_end_cm"], 4))
    line("peak load, filtered (raw), N", lambda r: f"{fmt(r['peak_filtered_N'], 1)} ({fmt(r['peak_N'], 1)})")
    line("energy absorbed to 5.6 ms / to the end, mJ",
         lambda r: f"{fmt(r['work_5_6_J'] * 1e3, 2)} / {fmt(r['work_end_J'] * 1e3, 2)}")
    line("broken bonds at 5.6 ms", lambda r: " ".join(f"{k} {v}" for k, v in r["damage_5_6"].items()))
    line("broken bonds at the end", lambda r: " ".join(f"{k} {v}" for k, v in r["damage_end"].items()))
    line("delaminated length at the end, cm (interface bonds x r0/2)",
         lambda r: fmt(r["interface_end"] * r["r0"] / 2, 2))
    line("crack entered the layer", lambda r: "yes" if r["entered_layer"] else "no")
    line("first break, ms at (x, y cm)", lambda r: f"{fmt(r['first_break_ms'])} {r['first_break']}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hlpm", default="build/hlpm")
    ap.add_argument("--out", default="out/beam_sensitivity")
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--reuse", action="store_true", help="summarise existing runs, run only missing ones")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    results = []
    for case in CASES:
        if a.only and case["name"] not in a.only:
            continue
        slug = case["name"].split(" ")[0]
        d = os.path.join(a.out, slug)
        if not (a.reuse and os.path.exists(f"{d}/summary.json")):
            path = os.path.join(a.out, slug + ".toml")
            with open(path, "w") as f:
                f.write(scene(dict(case, name=slug)))
            t0 = time.time()
            subprocess.run([a.hlpm, "run", path, "--out", d, "--force", "--quiet", "--threads", "1",
                            "--snapshots-every", "0", "--checkpoint-every", "0"], check=False)
            print(f"{slug}: {time.time() - t0:.0f} s", file=sys.stderr)
        r = summarise(case, d)
        results.append(r)
    table(results)
    comparison(results)
    with open(os.path.join(a.out, "table.json"), "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
