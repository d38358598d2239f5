"""Opens a run's snapshots.xdmf with ParaView's XDMF reader, as a user's ParaView does, and
checks what ParaView sees against snapshots.h5 read directly with h5py: the time steps, a
particle block (one vertex per particle, point arrays fracture_density and material, the
positions of the snapshot) and a bond block (one two-point line per intact bond of the
snapshot), at every time step.

Run by ParaView's Python, which needs no display for reading:
    pvpython paraview_check.py RUN_DIR [--snapshots N] [--particles N] [--reader Xdmf3ReaderT|XDMFReader]
--snapshots and --particles state what the caller expects independently of the files.
Exit 0 when every check passes; otherwise each failure is printed and the exit status is 1
(2 for bad arguments).
"""
import argparse
import sys
from pathlib import Path

import h5py
import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (VTK_LINE, VTK_POLY_LINE, VTK_POLY_VERTEX, VTK_VERTEX,
                                           vtkMultiBlockDataSet)

errors = []


def check(cond, message):
    if not cond:
        errors.append(message)
    return cond


def cell_points(grid):
    """(cells, points per cell) array of a grid whose cells all have the same size, or None."""
    n = grid.GetNumberOfCells()
    if n == 0:
        return np.zeros((0, 0), dtype=np.int64)
    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    sizes = np.diff(offsets)
    if not np.all(sizes == sizes[0]):
        return None
    return vtk_to_numpy(cells.GetConnectivityArray()).reshape(n, int(sizes[0]))


def cell_types(grid):
    return {grid.GetCellType(i) for i in range(grid.GetNumberOfCells())}


def point_array(grid, name):
    a = grid.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def check_particles(s, grid, h5, n):
    where = f"time step {s}, particle block"
    check(grid.GetNumberOfPoints() == n, f"{where}: {grid.GetNumberOfPoints()} points, expected {n}")
    check(grid.GetNumberOfCells() == n, f"{where}: {grid.GetNumberOfCells()} cells, expected one per particle")
    check(cell_types(grid) <= {VTK_VERTEX, VTK_POLY_VERTEX}, f"{where}: cells that are not vertices")
    if grid.GetNumberOfPoints() != n:
        return
    body = h5["particles/body"]
    xyz = vtk_to_numpy(grid.GetPoints().GetData())
    check(np.array_equal(xyz[:, :2], body["position/value"][s]), f"{where}: positions are not snapshot {s}'s")
    check(np.all(xyz[:, 2] == 0), f"{where}: z is not 0")
    for name in ("fracture_density", "material"):
        values = point_array(grid, name)
        if check(values is not None, f"{where}: no point array {name}"):
            check(np.array_equal(values, body[name]["value"][s]), f"{where}: {name} is not snapshot {s}'s")


def check_bonds(s, grid, h5):
    where = f"time step {s}, bond block"
    off = int(h5["parameters/intact_bond_offset"][s])
    count = int(h5["parameters/intact_bond_count"][s])
    pairs = h5["parameters/intact_bond_pairs"][off:off + count]
    check(grid.GetNumberOfCells() == count, f"{where}: {grid.GetNumberOfCells()} lines, the snapshot has {count} intact bonds")
    check(cell_types(grid) <= {VTK_LINE, VTK_POLY_LINE}, f"{where}: cells that are not lines")
    ends = cell_points(grid)
    if check(ends is not None and (count == 0 or ends.shape[1] == 2), f"{where}: lines that do not join two points"):
        check(ends.shape[0] == count and np.array_equal(ends, pairs), f"{where}: the lines are not the snapshot's intact bonds")
    if grid.GetNumberOfPoints() == h5["particles/body/id"].shape[0]:
        xyz = vtk_to_numpy(grid.GetPoints().GetData())
        check(np.array_equal(xyz[:, :2], h5["particles/body/position/value"][s]), f"{where}: points are not snapshot {s}'s")
    else:
        check(False, f"{where}: {grid.GetNumberOfPoints()} points, not one per particle")


def main():
    parser = argparse.ArgumentParser(description="Checks snapshots.xdmf as ParaView reads it against snapshots.h5")
    parser.add_argument("run", type=Path)
    parser.add_argument("--snapshots", type=int, help="the number of time steps expected")
    parser.add_argument("--particles", type=int, help="the number of particles expected")
    parser.add_argument("--reader", default="Xdmf3ReaderT", choices=("Xdmf3ReaderT", "XDMFReader"))
    args = parser.parse_args()

    xdmf = args.run / "snapshots.xdmf"
    if not check(xdmf.is_file() and (args.run / "snapshots.h5").is_file(), f"{args.run}: no snapshots.xdmf and snapshots.h5"):
        return finish()
    h5 = h5py.File(args.run / "snapshots.h5", "r")
    complete = int(h5["parameters"].attrs["complete_snapshots"])
    n = h5["particles/body/id"].shape[0]
    times = h5["particles/body/position/time"][:complete]

    if args.reader == "Xdmf3ReaderT":
        reader = simple.Xdmf3ReaderT(FileName=[str(xdmf)])
    else:
        reader = simple.XDMFReader(FileNames=[str(xdmf)])
    reader.UpdatePipelineInformation()
    steps = list(reader.TimestepValues)
    if args.snapshots is not None:
        check(len(steps) == args.snapshots, f"ParaView reads {len(steps)} time steps, expected {args.snapshots}")
    if args.particles is not None:
        check(n == args.particles, f"snapshots.h5 holds {n} particles, expected {args.particles}")
    check(len(steps) == complete, f"ParaView reads {len(steps)} time steps, snapshots.h5 counts {complete} complete snapshots")
    check(np.array_equal(np.array(steps, dtype=np.float64), times), "ParaView's time steps are not the snapshots' times")

    algorithm = reader.GetClientSideObject()  # the VTK reader itself (pvpython runs a built-in server)
    for s, t in enumerate(steps[:complete]):
        reader.UpdatePipeline(time=t)
        data = algorithm.GetOutputDataObject(0)
        if not check(isinstance(data, vtkMultiBlockDataSet) and data.GetNumberOfBlocks() == 2,
                     f"time step {s}: not two blocks (particles, bonds)"):
            continue
        check_particles(s, data.GetBlock(0), h5, n)
        check_bonds(s, data.GetBlock(1), h5)
    if not errors:
        print(f"paraview_check: {args.reader} reads {len(steps)} time steps, {n} particles with fracture_density "
              f"and material, and the intact bonds, as snapshots.h5 holds them")
    return finish()


def finish():
    for e in errors:
        print("paraview_check:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
