#!/usr/bin/env python3
"""Prints the beams' comparison table of make reproduce from their summary.json files."""
import json
import sys


def main(dirs):
    cols = ["run", "peak_load_N", "peak_filtered_N", "first_break_ms", "disp_at_peak_cm", "energy_J", "broken_by_material", "interface", "entered_layer",
            "wall_s"]
    widths = [24, 13, 17, 16, 16, 11, 30, 10, 14, 8]
    print("".join(c.ljust(w) for c, w in zip(cols, widths)))
    for d in dirs:
        with open(f"{d}/summary.json") as f:
            s = json.load(f)
        damage = " ".join(f"{k}={v}" for k, v in s["broken_bonds_by_material"].items())
        first = s.get("first_break_time_ms")
        row = [s["scene"], f"{s['peak_load_N']:.2f}", f"{s.get('peak_load_filtered_N', float('nan')):.2f}",
               "-" if first is None else f"{first:.3f}", f"{s['displacement_at_peak_cm']:.4f}",
               f"{s['energy_absorbed_J']:.4f}", damage, str(s["interface_broken_bonds"]),
               "yes" if s["crack_entered_layer"] else "no", f"{s['wall_time_s']:.1f}"]
        print("".join(c.ljust(w) for c, w in zip(row, widths)))
    print()
    for d in dirs:
        print(f"{d}/: summary.json, load_displacement.csv, crack_tip.csv, energy.csv, scene.toml")


if __name__ == "__main__":
    main(sys.argv[1:])
