#!/usr/bin/python3
"""Checks a run's snapshots.h5 and snapshots.xdmf with readers that are not hlpm's: h5py for
the H5MD structure and the chunk layout, the XML parser for the XDMF, whose every dataset
reference must name a dataset that exists with the stated dimensions and holds the values of
its snapshot in the H5MD series.

Usage: check_snapshots.py RUN_DIR [--same-as OTHER_RUN_DIR]
With --same-as, every dataset of the two snapshots.h5 must hold bitwise the same values.
Exit 0 when all checks pass; otherwise each failure is printed and the exit status is 1.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

errors = []


def check(cond, message):
    if not cond:
        errors.append(message)
    return cond


def datasets(f):
    names = []
    f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    return sorted(names)


def check_h5md(f):
    check("h5md" in f, "no /h5md group")
    if "h5md" not in f:
        return 0
    check(list(f["h5md"].attrs.get("version", [])) == [1, 1], "/h5md@version is not [1, 1]")
    for g in ("author", "creator"):
        check(g in f["h5md"] and "name" in f["h5md"][g].attrs, f"/h5md/{g}@name missing")
    check("version" in f["h5md/creator"].attrs, "/h5md/creator@version missing")
    check("particles" in f and len(f["particles"]) >= 1, "no particles group")
    body = f["particles/body"]
    box = body["box"]
    check(int(box.attrs["dimension"]) == 2, "box@dimension is not 2")
    check([b.decode() if isinstance(b, bytes) else b for b in box.attrs["boundary"]] == ["none", "none"],
          "box@boundary is not [none, none]")
    n = body["id"].shape[0]
    complete = int(f["parameters"].attrs["complete_snapshots"])
    for name, row in (("position", (n, 2)), ("velocity", (n, 2)), ("fracture_density", (n,)), ("material", (n,))):
        g = body[name]
        if not check(all(k in g for k in ("step", "time", "value")), f"{name}: step, time, value required"):
            continue
        check(g["value"].shape[1:] == row, f"{name}/value has records {g['value'].shape[1:]}, expected {row}")
        check(g["step"].shape[0] == g["time"].shape[0] == g["value"].shape[0] >= complete,
              f"{name}: step, time, value hold different counts or fewer than complete_snapshots")
        check(np.all(np.diff(g["time"][:complete]) > 0), f"{name}/time does not increase")
    check(body["position/value"].attrs["unit"] in (b"cm", "cm"), "position/value@unit is not cm")
    check(body["position/time"].attrs["unit"] in (b"s", "s"), "position/time@unit is not s")
    bonds = f["connectivity/bonds"]
    check(bonds.ndim == 2 and bonds.shape[1] == 2, "connectivity/bonds is not (B, 2)")
    check(bonds.shape[0] == 0 or (bonds[()].min() >= 0 and bonds[()].max() < n), "bond ends outside the particles")
    ref = bonds.attrs["particles_group"]
    check(f[ref].name == "/particles/body", "connectivity/bonds@particles_group does not name /particles/body")
    check(f["observables/bond_break_time"].shape == (bonds.shape[0],), "bond_break_time is not one per bond")
    return complete


def check_chunks_written_once(f, complete):
    """A compressed chunk written a second time moves in the file, and a kill before the index
    that points to it is flushed loses records already counted complete. So every compressed
    series holds one record a chunk, or (the intact bond pairs) slabs that fill whole chunks."""
    def visit(name, o):
        if not isinstance(o, h5py.Dataset) or o.compression is None or o.maxshape[0] is not None:
            return
        if name == "parameters/intact_bond_pairs":
            rows = o.chunks[0]
            check(o.shape[0] % rows == 0, f"{name}: {o.shape[0]} rows, not whole chunks of {rows}")
            offsets = f["parameters/intact_bond_offset"][:complete]
            check(np.all(offsets % rows == 0), f"{name}: a snapshot's slab starts inside a chunk")
            counts = f["parameters/intact_bond_count"][:complete]
            for off, n in zip(offsets, counts):
                pad = o[off + n:(off + n + rows - 1) // rows * rows]
                check(np.all(pad == -1), f"{name}: padding after the slab at {off} is not (-1, -1)")
        else:
            check(o.chunks[0] == 1, f"{name}: compressed with {o.chunks[0]} records a chunk")
    f.visititems(visit)


def check_hdf_item(item, run, files):
    fname, _, path = item.text.strip().partition(":")
    if not check(fname == "snapshots.h5", f"XDMF names file {fname}"):
        return None
    f = files.setdefault(fname, h5py.File(run / fname, "r"))
    if not check(path in f, f"XDMF names {path}, which does not exist"):
        return None
    dims = tuple(int(v) for v in item.attrib["Dimensions"].split())
    check(f[path].shape == dims, f"XDMF gives {path} dimensions {dims}, the file {f[path].shape}")
    return f[path][()]


def check_xdmf(run, complete):
    """Every array the XDMF names exists with the dimensions it states and holds the values of
    its snapshot in the H5MD series (no hyperslabs: readers disagree on them)."""
    root = ET.parse(run / "snapshots.xdmf").getroot()
    check(root.tag == "Xdmf", "root element is not Xdmf")
    check(not any(i.attrib.get("ItemType") == "HyperSlab" for i in root.iter("DataItem")), "a HyperSlab item")
    files = {}
    collections = root.findall("Domain/Grid")
    check([c.attrib.get("Name") for c in collections] == ["particles", "bonds"], "collections particles, bonds")
    h5 = h5py.File(run / "snapshots.h5", "r")
    body = h5["particles/body"]
    times = body["position/time"][:complete]
    for c in collections:
        check(c.attrib.get("CollectionType") == "Temporal", "a collection is not temporal")
        grids = c.findall("Grid")
        check(len(grids) == complete, f"{c.attrib['Name']}: {len(grids)} grids for {complete} complete snapshots")
        for s, g in enumerate(grids):
            check(float(g.find("Time").attrib["Value"]) == times[s], f"grid {s}: time differs from the file")
            for item in g.iter("DataItem"):
                check(item.attrib.get("Format") == "HDF", f"grid {s}: a DataItem not in the HDF5 file")
            xy = check_hdf_item(g.find("Geometry/DataItem"), run, files)
            if xy is not None:
                check(np.array_equal(xy, body["position/value"][s]), f"grid {s}: geometry is not snapshot {s}")
            topo = g.find("Topology")
            cells = check_hdf_item(topo.find("DataItem"), run, files)
            if topo.attrib["TopologyType"] == "Polyline":
                off = int(h5["parameters/intact_bond_offset"][s])
                n = int(h5["parameters/intact_bond_count"][s])
                check(int(topo.attrib["NumberOfElements"]) == n, f"grid {s}: bond count")
                if cells is not None:
                    check(np.array_equal(cells, h5["parameters/intact_bond_pairs"][off:off + n]),
                          f"grid {s}: bonds are not the snapshot's intact bonds")
            for attr in g.findall("Attribute"):
                name = attr.attrib["Name"]
                values = check_hdf_item(attr.find("DataItem"), run, files)
                if check(name in body, f"grid {s}: attribute {name} is not a series") and values is not None:
                    check(np.array_equal(values, body[name]["value"][s]), f"grid {s}: {name} is not snapshot {s}")


def main():
    run = Path(sys.argv[1])
    with h5py.File(run / "snapshots.h5", "r") as f:
        complete = check_h5md(f)
        check_chunks_written_once(f, complete)
    check_xdmf(run, complete)
    if len(sys.argv) == 4 and sys.argv[2] == "--same-as":
        a, b = h5py.File(run / "snapshots.h5", "r"), h5py.File(Path(sys.argv[3]) / "snapshots.h5", "r")
        check(datasets(a) == datasets(b), "the two files hold different datasets")
        for name in datasets(a):
            if name in b:
                check(a[name].shape == b[name].shape and a[name][()].tobytes() == b[name][()].tobytes(),
                      f"{name} differs")
    for e in errors:
        print("check_snapshots:", e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
