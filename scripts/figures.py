#!/usr/bin/env python3
"""The paper's figures from hlpm's runs: frames into OUT/figures/, and the docs page.

Usage:
  figures.py OUT EXPERIMENT...     copy the figure frames of finished runs (OUT/EXPERIMENT,
                                   made with frames on) into OUT/figures/
  figures.py --docs [--out OUT] [--hlpm BIN]
                                   the same for every figure (running, with the flags below,
                                   each experiment OUT lacks), then small copies into
                                   docs/figures/ and the page docs/figures.md beside the
                                   paper's findings (docs/model.md 7)

Frames are picked from each run's frames/frames.csv by simulated time or by what the crack
did, never by frame number, so the choice survives a change of frame interval. The plates are
shown at the paper's times and at the same crack length (the tip past 10 cm), since the
times differ (docs/results_plates.md).
"""
import bisect
import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PLATES = ["notched_plate_ductile", "notched_plate_intermediate", "notched_plate_brittle"]
BEAMS = ["beam_bare", "beam_retrofit_top", "beam_retrofit_bottom", "beam_bare_nu020"]
# The flags make reproduce uses; the plates' frames every 0.05 ms lie within 0.025 ms of the
# paper's times, the beams' every 0.28 ms hold BEAM_TIME.
RUN_FLAGS = {p: ["--frames-every", "0.05"] for p in PLATES}
RUN_FLAGS["notched_plate_brittle"] += ["--closeup-frames"]
RUN_FLAGS.update({b: ["--frames-every", "0.28"] for b in BEAMS})
# The systems the paper cites (docs/model.md 6.4-6.5): random holes, and the indenter on each polymer.
HOLES = "plate_random_holes"
INDENTERS = {"indenter_nylon66": ("Fig. 3", "nylon-6,6", 1.87), "indenter_vinyl_ester": ("Fig. 4", "vinyl ester", 1.91)}
SYSTEMS = [HOLES] + list(INDENTERS)
RUN_FLAGS[HOLES] = ["--frames-every", "0.05"]
RUN_FLAGS.update({i: ["--frames-every", "0.2"] for i in INDENTERS})

# The paper's figure times, ms (docs/model.md 7): stage (a) of Figs. 7-9, the brittle close-up
# of Fig. 10, and the beams of Figs. 11-13.
PAPER_STAGE_A = {"notched_plate_ductile": 7.08, "notched_plate_intermediate": 3.66, "notched_plate_brittle": 2.58}
PAPER_FIG = {"notched_plate_ductile": "Fig. 7", "notched_plate_intermediate": "Fig. 8",
             "notched_plate_brittle": "Fig. 9"}
STAGE_B_DELAY = 0.06  # ms, the paper's propagation stage after (a)
PAPER_CLOSEUP = 3.3
BEAM_TIME = 5.6
BEAM_STAGE_DEPTH = 0.63  # cm: half the brittle beam's 1.256 cm (docs/model.md 6.2)
VISIBLE_TIP_X = 10.0  # cm: the tip past it is the plates' stage (a) at equal crack length
CLOSEUP_TIP_MAX = 50.0  # cm: beyond it the cracks from the grips' far corners join (results_plates.md)
DOCS_WIDTH = 480


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", "nan") else None


def nearest(rows, ms):
    return min(rows, key=lambda r: abs(float(r["time_ms"]) - ms))


def first_tip_past(rows, x):
    """The first row whose main-crack tip has x at or past x (None if never)."""
    return next((r for r in rows if (num(r, "tip_x_cm") or -1) >= x), None)


def framed(out, name, tip_rows):
    """The samples of tip_rows that frames show (each frame shows the crack reading of the last
    sample at or before its time), so that what a figure says of a sample is what its frame
    shows; all of them when the run has no frames."""
    index = out / name / "frames" / "frames.csv"
    if not index.exists():
        return tip_rows
    times = [float(r["time_ms"]) for r in tip_rows]
    shown = set()
    for f in read_csv(index):
        i = bisect.bisect_right(times, float(f["time_ms"]) + 1e-9) - 1
        if i >= 0:
            shown.add(i)
    return [tip_rows[i] for i in sorted(shown)]


def closeup_sample(tip_rows):
    """Propagation with microcracks ahead: the first sample with the most microcracks ahead while
    the tip is between the visible stage and the far-edge link-up; None if there is none.
    Given framed() rows, the sample of a frame."""
    during = [r for r in tip_rows if VISIBLE_TIP_X <= (num(r, "tip_x_cm") or -1) < CLOSEUP_TIP_MAX]
    if not during:
        return None
    most = max(int(r["microcracks_ahead"]) for r in during)
    return next(r for r in during if int(r["microcracks_ahead"]) == most)


def picks(out, name):
    """[(label, time_ms or "last", kind, caption)] of one experiment."""
    if name in PLATES:
        a = PAPER_STAGE_A[name]
        tip = read_csv(out / name / "crack_tip.csv")
        # The first frame with the tip past the visible-crack length, and the one 0.06 ms after it.
        visible = first_tip_past(read_csv(out / name / "frames" / "frames.csv"), VISIBLE_TIP_X)
        p = [("paper_a", a, "frame", f"paper's (a), {a:g} ms"),
             ("paper_b", a + STAGE_B_DELAY, "frame", f"paper's (b), {a + STAGE_B_DELAY:g} ms")]
        if visible:
            t = float(visible["time_ms"])
            p += [("length_a", t, "frame", f"tip past {VISIBLE_TIP_X:g} cm, {t:.2f} ms"),
                  ("length_b", t + STAGE_B_DELAY, "frame", f"0.06 ms later, {t + STAGE_B_DELAY:.2f} ms")]
        p.append(("final", "last", "frame", "final"))
        if name == "notched_plate_brittle":
            c = closeup_sample(framed(out, name, tip))
            if c:
                p.append(("closeup", float(c["time_ms"]), "closeup", f"tip close-up, {float(c['time_ms']):.2f} ms"))
        return p
    if name in SYSTEMS:
        return system_picks(out, name)
    p = [("t5.6ms", BEAM_TIME, "frame", f"{BEAM_TIME:g} ms")]
    stage = beam_stage(read_csv(out / name / "frames" / "frames.csv"))
    if stage:
        t = float(stage["time_ms"])
        p.append(("stage", t, "frame", f"main crack's tip at y = {float(stage['tip_y_cm']):.2f} cm, {t:.2f} ms"))
    p.append(("final", "last", "frame", "final, 10 ms"))
    return p


def system_picks(out, name):
    """The first frame after the first break, the striker's peak force (indenters), the end."""
    s = summary(out, name)
    p = []
    first = s.get("first_break_time_ms")
    if name in INDENTERS:
        t = s["indenter"]["peak_contact_force_time_ms"]
        p.append(("peak", t, "frame", f"the frame nearest the peak contact force ({t:.2f} ms)"))
    if first is not None:
        frames = read_csv(out / name / "frames" / "frames.csv")
        after = next((r for r in frames if float(r["time_ms"]) >= first), None)
        if after:
            t = float(after["time_ms"])
            p.append(("first_break", t, "frame", f"first frame after the first break, {t:.2f} ms"))
    p.append(("final", "last", "frame", f"final, {s['end_time_ms']:.2f} ms"))
    return p


def beam_stage(frame_rows):
    """The beams at one stage whatever its time: the first frame whose main crack reaches
    BEAM_STAGE_DEPTH (half the brittle beam's depth) above the bottom mid-span mouth; None if
    the main crack never does."""
    return next((r for r in frame_rows if int(r["broken_bonds"]) > 0 and (num(r, "tip_y_cm") or -1) >= BEAM_STAGE_DEPTH),
                None)


def place(src, target):
    """target as a second name of src's bytes where the file system allows (a figure then takes
    no disk of its own), else a copy."""
    target.unlink(missing_ok=True)
    try:
        os.link(src, target)
    except OSError:
        shutil.copyfile(src, target)


def copy_figures(out, names):
    """Copies the picked frames to OUT/figures/; returns {name: [(label, png, frame time, caption)]}."""
    dest = out / "figures"
    dest.mkdir(parents=True, exist_ok=True)
    made = {}
    for name in names:
        frames = out / name / "frames"
        index = frames / "frames.csv"
        if not index.exists():
            print(f"figures: {name}: no frames (run it with --frames-every)", file=sys.stderr)
            continue
        rows = read_csv(index)
        if not rows:
            continue
        for label, when, kind, caption in picks(out, name):
            row = rows[-1] if when == "last" else nearest(rows, when)
            src = frames / row["file"].replace("frame_", kind + "_")
            if not src.exists():
                print(f"figures: {name}: {src} missing", file=sys.stderr)
                continue
            target = dest / f"{name}_{label}.png"
            place(src, target)
            made.setdefault(name, []).append((label, target, float(row["time_ms"]), caption))
            print(f"{target}  (t = {float(row['time_ms']):.3f} ms, {row['broken_bonds']} broken bonds)")
    return made


def ensure_runs(out, hlpm):
    for name, flags in RUN_FLAGS.items():
        run = out / name
        if (run / "frames" / "frames.csv").exists() and (run / "summary.json").exists():
            continue
        cmd = [str(hlpm), "run", name, "--out", str(run), "--force", "--quiet"] + flags
        print("figures: " + " ".join(cmd), file=sys.stderr)
        subprocess.run(cmd, check=True, cwd=ROOT)


def shrink(src, dst):
    """A DOCS_WIDTH-wide indexed-colour copy (ffmpeg's palette filters; the renderer's colours are few)."""
    vf = (f"scale={DOCS_WIDTH}:-1:flags=area,split[a][b];[a]palettegen=max_colors=64[p];"
          "[b][p]paletteuse=dither=none")
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i", str(src), "-vf", vf, str(dst)], check=True)


# ---- the page ------------------------------------------------------------------------------

def summary(out, name):
    return json.loads((out / name / "summary.json").read_text())


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def img(made, name, label, width=240):
    for lab, png, t, caption in made.get(name, []):
        if lab == label:
            return f'<img src="figures/{png.name}" width="{width}" alt="{name} {caption}"><br>{caption}'
    return "(no frame)"


def cracks_at(out, name, ms):
    rows = read_csv(out / name / "cracks.csv") if (out / name / "cracks.csv").exists() else []
    return [r for r in rows if float(r["start_time_ms"]) <= ms]


def describe_cracks(cracks):
    """The main crack, the secondary cracks of 5 bonds or more one by one, the rest counted."""
    if not cracks:
        return "no crack"
    parts, small = [], 0
    for c in cracks:
        if c["role"] == "secondary" and int(c["broken_bonds"]) < 5:
            small += 1
            continue
        parts.append(f"{c['role']} crack at x = {float(c['x_min_cm']):.2f}-{float(c['x_max_cm']):.2f} cm, "
                     f"y up to {float(c['y_max_cm']):.2f} cm, from {float(c['start_time_ms']):.2f} ms "
                     f"({c['broken_bonds']} bonds by the end)")
    if small:
        parts.append(f"{small} secondary crack(s) of 1-4 bonds")
    return "; ".join(parts)


def load_row(out, name, ms):
    return nearest(read_csv(out / name / "load_displacement.csv"), ms)


def plate_rows(out, made):
    s = {p: summary(out, p) for p in PLATES}
    tips = {p: read_csv(out / p / "crack_tip.csv") for p in PLATES}
    visible = {p: first_tip_past(tips[p], VISIBLE_TIP_X) for p in PLATES}
    tv = {p: float(visible[p]["time_ms"]) if visible[p] else None for p in PLATES}
    rows = []
    for p in PLATES:
        a = PAPER_STAGE_A[p]
        at_a, at_b = nearest(tips[p], a), nearest(tips[p], a + STAGE_B_DELAY)
        cut = s[p]["cut_through_time_ms"]
        later = nearest(tips[p], tv[p] + STAGE_B_DELAY) if tv[p] else None
        shows = (f"at {a:g} ms: tip x = {fmt(num(at_a, 'tip_x_cm'))} cm, {at_a['broken_bonds']} bonds; "
                 f"at {a + STAGE_B_DELAY:g} ms: tip x = {fmt(num(at_b, 'tip_x_cm'))} cm. First sample with the tip past 10 cm: "
                 f"{fmt(tv[p], 3)} ms, 0.06 ms later at {fmt(num(later, 'tip_x_cm') if later else None)} cm; "
                 f"first break {fmt(s[p]['first_break_time_ms'], 3)} ms, cut through {fmt(cut, 3)} ms")
        if cut is not None and cut <= a:
            verdict = (f"no: at the paper's (a) the strip is already cut through; the tip passes 10 cm "
                       f"{a - tv[p]:.2f} ms before it, at {tv[p] / a:.2f} of the paper's time")
        elif tv[p] is not None and tv[p] < a:
            verdict = (f"no: at the paper's (a) the crack is past the visible stage; the tip passes 10 cm "
                       f"{a - tv[p]:.2f} ms before it, at {tv[p] / a:.2f} of the paper's time")
        else:
            verdict = "yes: a forming crack at the paper's time"
        images = "<br>".join(img(made, p, l) for l in ("paper_a", "paper_b", "length_a", "length_b", "final"))
        rows.append((f"{PAPER_FIG[p]}, {p.replace('notched_plate_', '')} plate: crack formation (a) at {a:g} ms, "
                     f"propagation (b) 0.06 ms later, then the final pattern", images, shows, verdict))

    ratio = [tv[p] / tv["notched_plate_brittle"] if tv[p] and tv["notched_plate_brittle"] else None for p in PLATES]
    order = all(tv[p] is not None for p in PLATES) and tv[PLATES[0]] > tv[PLATES[1]] > tv[PLATES[2]]
    speeds = [s[p]["mean_crack_speed_m_per_s"] for p in PLATES]
    faster = all(v is not None for v in speeds) and speeds[0] < speeds[1] < speeds[2]
    rows.append(("Times of (a) in the ratio 2.74 : 1.42 : 1 (ductile : intermediate : brittle); the less ductile, "
                 "the sooner the crack develops and the faster it runs", "(the frames above)",
                 f"tip past 10 cm at times in the ratio {' : '.join(fmt(r) for r in ratio)}; mean tip speed "
                 f"(first break to cut-through) {', '.join(fmt(v, 0) for v in speeds)} m/s (ductile, intermediate, "
                 "brittle)",
                 ("yes" if order and faster else "no") + ": the order of the times is "
                 + ("kept" if order else "not kept") + " and the speeds " + ("rise" if faster else "do not rise")
                 + " with brittleness; the ratio is " + " : ".join(fmt(r) for r in ratio) + " against 2.74 : 1.42 : 1"))
    rough = [s[p]["roughness_cm"] for p in PLATES]
    smoother = rough[0] < rough[2]
    rows.append(("Low ductility: unstable crack on a zigzag path with varying speed; high ductility: steadier "
                 "growth on a smoother path", "(the final frames above)",
                 f"path roughness {', '.join(fmt(r, 3) for r in rough)} cm; largest tip speed "
                 f"{', '.join(fmt(s[p]['max_crack_speed_m_per_s'], 0) for p in PLATES)} m/s "
                 "(ductile, intermediate, brittle)",
                 "yes: the brittle path is the rougher" if smoother else
                 "no: the ductile path is as rough or rougher than the brittle one"))

    b = "notched_plate_brittle"
    c = closeup_sample(framed(out, b, tips[b]))
    end = s[b]["end_time_ms"]
    if c:
        shows = (f"the run ends at {end:.2f} ms, before the paper's {PAPER_CLOSEUP:g} ms; the matching stage is "
                 f"propagation: at {float(c['time_ms']):.2f} ms (tip x = {fmt(num(c, 'tip_x_cm'))} cm) "
                 f"{c['microcracks_ahead']} microcrack(s) ahead of the tip, the most while the tip runs from "
                 f"{VISIBLE_TIP_X:g} to {CLOSEUP_TIP_MAX:g} cm; up to {s[b]['microcracks_max']} over the run, "
                 "the rest from the grips' far corners")
        verdict = ("partly: microcracks ahead of the tip exist, but few" if int(c["microcracks_ahead"]) > 0
                   else "no: no microcrack ahead of the tip while it runs")
    else:
        shows, verdict = "no propagation stage in the run", "no"
    rows.append((f"Fig. 10, brittle plate, tip close-up at {PAPER_CLOSEUP:g} ms: microcracks form ahead of the main "
                 "crack and attract it (the zigzag)", img(made, b, "closeup", 480), shows, verdict))
    return rows


BEAM_CLAIMS = {
    "beam_bare": ("Fig. 11, bare beam at 5.6 ms: a zigzag flexural crack below the point load; no support crack"),
    "beam_retrofit_top": ("Fig. 13 (a), ductile layer on top, 5.6 ms: the vertical crack grows up to the layer and "
                          "is arrested without entering it, while the interface delaminates"),
    "beam_retrofit_bottom": ("Fig. 13 (b), ductile layer at the bottom, 5.6 ms: a wedge-shaped damaged zone under the "
                             "load and some delamination"),
    "beam_bare_nu020": "(not in the paper) the bare beam at nu = 0.2, angular springs on, 5.6 ms",
}


def first_row(rows, key):
    """The first load_displacement.csv row where column key is above 0 (None if never)."""
    return next((r for r in rows if float(r[key]) > 0), None)


def beam_rows(out, made):
    rows = []
    state = {}
    for b in BEAMS:
        if not (out / b / "summary.json").exists():
            continue
        s = summary(out, b)
        cr = cracks_at(out, b, BEAM_TIME)
        ld_rows = read_csv(out / b / "load_displacement.csv")
        ld, last = nearest(ld_rows, BEAM_TIME), ld_rows[-1]
        mains = [c for c in cr if c["role"] == "main"]
        secondary = [c for c in cr if c["role"] == "secondary"]
        # Secondary cracks that start within 1 cm of a beam end are support cracks; the others
        # are microcracks around the main crack.
        ends = (0.0, 12.7)  # the predefined beams' ends, docs/model.md 6.2
        at_supports = [c for c in secondary if min(abs(float(c["start_x_cm"]) - e) for e in ends) < 1.0]
        damage = {k[len("broken_bonds_"):]: int(float(v)) for k, v in ld.items() if k.startswith("broken_bonds_")}
        damage_end = {k[len("broken_bonds_"):]: int(float(v)) for k, v in last.items() if k.startswith("broken_bonds_")}
        interface = int(float(ld["interface_broken_bonds"]))
        interface_end = int(float(last["interface_broken_bonds"]))
        first_interface = first_row(ld_rows, "interface_broken_bonds")
        entered = s.get("crack_entered_layer")
        stage = beam_stage(read_csv(out / b / "frames" / "frames.csv"))
        state[b] = (ld, mains, interface)
        first = s.get("first_break_time_ms")
        shows = (f"first break {fmt(first)} ms at ({fmt(s.get('first_break_x_cm'))}, {fmt(s.get('first_break_y_cm'))}) cm. "
                 f"Cracks started by {BEAM_TIME:g} ms: {describe_cracks(cr)}. Bonds broken by then: "
                 + ", ".join(f"{k} {v}" for k, v in damage.items()) + f", interface {interface}; load "
                 f"{float(ld['load_N']):.1f} N, mid-span bottom deflection {float(ld['midspan_bottom_deflection_cm']):.3f} cm. "
                 + (f"The main crack reaches y = {BEAM_STAGE_DEPTH:g} cm at {float(stage['time_ms']):.2f} ms "
                    f"({stage['broken_bonds']} bonds). " if stage else "")
                 + "By 10 ms: " + ", ".join(f"{k} {v}" for k, v in damage_end.items())
                 + f", interface {interface_end}"
                 + (f" (the first at {float(first_interface['time_ms']):.2f} ms)" if first_interface else "")
                 + f", {s.get('compressive_broken_bonds', 0)} crushed; peak load (filtered) {fmt(s.get('peak_load_filtered_N'), 1)} N")
        if b == "beam_bare":
            verdict = ("yes" if mains and not at_supports else
                       "partly: a mid-span crack, and support cracks too" if mains else
                       "no at 5.6 ms: no mid-span crack by then" + ("; the cracks are at the supports" if at_supports else "")
                       + (f"; the flexural crack below the load comes later, at {fmt(first)} ms (beam theory's time, "
                          "results_beams.md)" if stage else ""))
        elif b == "beam_retrofit_top":
            if (mains or stage) and not entered:
                verdict = ("yes for the arrest: the crack grows up to the layer and never enters it; "
                           + (f"the interface delaminates ({interface_end} interface bonds by 10 ms), from "
                              f"{float(first_interface['time_ms']):.2f} ms" + (", after 5.6 ms" if interface == 0 else "")
                              if first_interface else "but the interface does not delaminate"))
                if at_supports:
                    verdict += "; support cracks as well"
            else:
                verdict = "no: " + ", ".join(x for x in [
                    "no mid-span crack by then" if not mains else "",
                    "the crack entered the layer" if entered else ""] if x)
        elif b == "beam_retrofit_bottom":
            crushed = s.get("compressive_broken_bonds", 0)
            verdict = ("yes" if mains and interface > 0 else
                       "no: " + ", ".join(x for x in [
                           (f"no damage under the load by then; {crushed} bond(s) crush under it from "
                            f"{fmt(first)} ms, no wedge" if crushed else "no damage under the load by then")
                           if not mains else "",
                           "no delamination" + (" by then" if interface_end else "") if interface == 0 else ""] if x))
        else:
            verdict = "no paper figure"
        images = "<br>".join(img(made, b, l, 480) for l in ("t5.6ms", "stage", "final") if l != "stage" or stage)
        rows.append((BEAM_CLAIMS[b], images, shows, verdict))
    if "beam_retrofit_top" in state and "beam_retrofit_bottom" in state:
        top, bottom = state["beam_retrofit_top"][0], state["beam_retrofit_bottom"][0]
        rows.append(("Both retrofitted beams hold together with the brittle part fractured; the bottom layer is "
                     "better: the smallest deflection at the mid-top", "(the frames above)",
                     f"the load moves the mid-top down at 50 cm/s in every beam (displacement control), so its "
                     f"deflection is the same; at {BEAM_TIME:g} ms the load is {float(top['load_N']):.1f} N (top layer) "
                     f"and {float(bottom['load_N']):.1f} N (bottom layer), the mid-span bottom deflection "
                     f"{float(top['midspan_bottom_deflection_cm']):.3f} and "
                     f"{float(bottom['midspan_bottom_deflection_cm']):.3f} cm",
                     "not comparable as stated: under displacement control the mid-top deflection is imposed"))
    return rows


def near_hole(x, y, holes, slack):
    """The first hole whose edge lies within slack cm of (x, y), or None."""
    return next((h for h in holes if ((x - float(h["x_cm"])) ** 2 + (y - float(h["y_cm"])) ** 2) ** 0.5
                 <= float(h["radius_cm"]) + slack), None)


def holes_row(out, made):
    """Fig. 2: where the cracks of the random-hole plate start and which holes they link."""
    s = summary(out, HOLES)
    holes = read_csv(out / HOLES / "holes.csv")
    cracks = [c for c in read_csv(out / HOLES / "cracks.csv") if int(c["broken_bonds"]) >= 5]
    slack = 0.1  # cm: two spacings, the staircase of a hole's edge
    started = [c for c in cracks if near_hole(float(c["start_x_cm"]), float(c["start_y_cm"]), holes, slack)]
    # A crack links the holes its box (grown by slack) reaches.
    def linked(c):
        return [h for h in holes
                if float(c["x_min_cm"]) - slack <= float(h["x_cm"]) + float(h["radius_cm"])
                and float(h["x_cm"]) - float(h["radius_cm"]) <= float(c["x_max_cm"]) + slack
                and float(c["y_min_cm"]) - slack <= float(h["y_cm"]) + float(h["radius_cm"])
                and float(h["y_cm"]) - float(h["radius_cm"]) <= float(c["y_max_cm"]) + slack]
    links = [len(linked(c)) for c in cracks]
    first = min(cracks, key=lambda c: float(c["start_time_ms"])) if cracks else None
    shows = (f"{len(holes)} holes; first break {fmt(s.get('first_break_time_ms'), 3)} ms"
             + (f", the first crack of 5 bonds or more from ({float(first['start_x_cm']):.2f}, "
                f"{float(first['start_y_cm']):.2f}) cm" if first else "")
             + f"; {len(started)} of the {len(cracks)} cracks of 5 bonds or more start within {slack:g} cm of a "
             f"hole's edge; their boxes reach {', '.join(str(n) for n in links)} hole(s); "
             f"{s['broken_bonds']} bonds broken by {s['end_time_ms']:.2f} ms")
    verdict = ("yes: the cracks start at holes and run from hole to hole" if cracks and len(started) == len(cracks)
               and max(links) >= 2 else
               "partly: " + ("some cracks start away from the holes" if len(started) < len(cracks) else
                             "no crack links two holes") if cracks else "no: no crack")
    images = "<br>".join(img(made, HOLES, l, 480) for l in ("first_break", "final"))
    return ("Fig. 2, epoxy plate with random holes in tension (Al-Ostaz and Jasiuk 1997; HLPM of "
            "Ostoja-Starzewski and Wang 2006): cracks start at the holes and link them", images, shows, verdict)


def indenter_rows(out, made):
    """Figs. 3-4: the striker's measures and where the slice's damage starts."""
    rows = []
    for name, (fig, polymer, v) in INDENTERS.items():
        if not (out / name / "summary.json").exists():
            continue
        s = summary(out, name)
        ind = s["indenter"]
        cracks = read_csv(out / name / "cracks.csv")
        first = min(cracks, key=lambda c: float(c["start_time_ms"])) if cracks else None
        depth = max(float(c["y_max_cm"]) for c in cracks) if cracks else None
        rebound = ind.get("rebound_velocity_m_per_s")
        shows = (f"impact at {fmt(ind.get('impact_velocity_m_per_s'))} m/s; peak contact force "
                 f"{fmt(ind['peak_contact_force_N'], 1)} N on the r0-thick slice at {fmt(ind['peak_contact_force_time_ms'])} ms; "
                 f"the striker {fmt(ind['displacement_at_peak_cm'], 3)} cm below its start then; "
                 + (f"rebound at {fmt(rebound)} m/s (restitution {fmt(ind.get('restitution'))}); " if rebound is not None
                    else f"no rebound: {fmt(ind['final_velocity_m_per_s'])} m/s at the end; ")
                 + (f"first break {fmt(s.get('first_break_time_ms'), 3)} ms at ({float(first['start_x_cm']):.2f}, "
                    f"{float(first['start_y_cm']):.2f}) cm, {s['broken_bonds']} bonds broken" if first else "no bond broken"))
        if not first:
            verdict = "no: no damage"
        elif float(first["start_y_cm"]) < 0.25 * depth:
            verdict = ("no: the slice fails in bending, a crack from the bottom face at mid-span through to the "
                       "striker, not a damaged zone under it")
        else:
            verdict = "yes: the damage starts under the striker"
        images = "<br>".join(img(made, name, l, 480) for l in ("peak", "first_break", "final"))
        rows.append((f"{fig}, rigid indenter at {v:g} m/s on {polymer} (Wang et al. 2008): dynamic failure, "
                     "damage under the indenter", images, shows, verdict))
    return rows


def system_rows(out, made):
    rows = [holes_row(out, made)] if (out / HOLES / "summary.json").exists() else []
    return rows + indenter_rows(out, made)


PAGE_HEAD = """# The paper's figures beside hlpm's

The frames of the paper's figures (docs/model.md 6 and 7), from `make reproduce`'s runs, beside
what the paper reports. Regenerate everything (runs that `out/` lacks, `out/figures/`, the
small copies in `docs/figures/` and this page) with one command:

    python3 scripts/figures.py --docs

The plates are shown at the paper's times and at the same crack length (the tip past 10 cm),
because hlpm's times are earlier than the paper's ([results_plates.md](results_plates.md));
the beams at the paper's 5.6 ms, with the scenes' supports as they stand
([model.md 6.2](model.md#6-the-papers-experiments)), at one stage whatever its time (the first
frame with the main crack's tip half the beam's depth, 0.63 cm, above the bottom mouth) and at
the end. Frames are drawn every 0.05 ms (plates) and 0.28 ms (beams), so
a frame's time is the nearest frame's, written under it. Cracks in the beams are those of
`cracks.csv` that had started by 5.6 ms ([outputs.md](outputs.md#crackscsv)); their bond
counts are at the end of the run. Each image is a {width}-pixel copy of the full frame in
`out/figures/`. Colour: fracture density (0 intact, 1 every bond broken); white gaps are cracks.
The systems of Figs. 2-4 ([model.md 6.4-6.5](model.md#64-plate-with-random-holes-in-tension)) are
shown at the first frame after the first break and at the end, the indenters also at the
striker's peak force; the frames draw the particles, not the striker (its path is
`indenter.csv`); forces are those on the lattice's slice, r0 thick.

| the paper reports | hlpm shows | the numbers | agree? |
|---|---|---|---|
"""


def write_page(out, made, docs):
    rows = plate_rows(out, made) + beam_rows(out, made) + system_rows(out, made)
    text = PAGE_HEAD.format(width=DOCS_WIDTH)
    for claim, images, numbers, verdict in rows:
        text += f"| {claim} | {images} | {numbers} | {verdict} |\n"
    (docs / "figures.md").write_text(text)


def main(argv):
    if len(argv) >= 2 and argv[1] == "--docs":
        args = argv[2:]
        out = Path(args[args.index("--out") + 1]) if "--out" in args else ROOT / "out"
        hlpm = Path(args[args.index("--hlpm") + 1]) if "--hlpm" in args else ROOT / "build" / "hlpm"
        ensure_runs(out, hlpm)
        made = copy_figures(out, PLATES + BEAMS + SYSTEMS)
        docs = ROOT / "docs"
        small = docs / "figures"
        if small.exists():
            shutil.rmtree(small)
        small.mkdir(parents=True)
        for name, pngs in made.items():
            for label, png, t, caption in pngs:
                shrink(png, small / png.name)
        write_page(out, made, docs)
        total = sum(f.stat().st_size for f in small.iterdir())
        print(f"docs/figures.md, docs/figures/ ({total / 1e6:.2f} MB)")
        return
    if len(argv) < 3:
        sys.exit(__doc__)
    copy_figures(Path(argv[1]), argv[2:])


if __name__ == "__main__":
    main(sys.argv)
