"""Opens a pecm XDMF index in ParaView (run with pvpython) and checks what a user sees there:
every snapshot as a time step, one vertex cell per particle, the point arrays rho e p c h m
matter id and the velocity (the vector v in 2D/3D, v_x in 1D), with the values of the HDF5 file.
It checks ParaView's "XDMF Reader" in every dimension and its "Xdmf3 Reader S" (the default
for .xdmf files) in 2D and 3D: the latter makes no points from a 1D file's X_Y_Z geometry.

usage: pvpython apps/paraview_check.py RUN.xdmf
Exit 0 when everything matches, 1 with the first difference otherwise.
"""
import sys

from script_usage import check_usage

check_usage(__doc__, 1)

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import XDMFReader, Xdmf3ReaderS


def fail(what):
    print("paraview check: " + what)
    sys.exit(1)


def compare(label, reader, names, expected, dimension):
    """The last snapshot as `reader` gives it against the HDF5 file; returns the arrays."""
    times = list(reader.TimestepValues)
    if len(times) != len(names):
        fail(f"{label}: {len(times)} time steps for {len(names)} snapshots")
    reader.UpdatePipeline(times[-1])
    grid = servermanager.Fetch(reader)
    if grid.IsA("vtkMultiBlockDataSet"):
        grid = grid.GetBlock(0)
    n = len(expected["rho"])
    if grid.GetNumberOfPoints() != n or grid.GetNumberOfCells() != n:
        fail(f"{label}: {grid.GetNumberOfPoints()} points and {grid.GetNumberOfCells()} cells "
             f"for {n} particles")
    data = grid.GetPointData()
    arrays = {data.GetArrayName(k): data.GetArray(k) for k in range(data.GetNumberOfArrays())}
    velocity = "v_x" if dimension == 1 else "v"
    for name in ("rho", "e", "p", "c", "h", "m", "matter", "id", velocity):
        if name not in arrays:
            fail(f"{label}: no point array '{name}' (arrays: {sorted(arrays)})")
        a = arrays[name]
        values = np.array([[a.GetComponent(i, c) for c in range(a.GetNumberOfComponents())]
                           for i in range(a.GetNumberOfTuples())])
        want = expected["v" if name == velocity else name].reshape(n, -1)
        if name == velocity and values.shape[1] == 3 > want.shape[1]:
            # The XDMF Reader makes a 2D vector a 3-vector with zero z.
            if np.any(values[:, want.shape[1]:]):
                fail(f"{label}: the velocity's padded components are not zero")
            values = values[:, : want.shape[1]]
        if values.shape != want.shape or not np.array_equal(values, want):
            fail(f"{label}: array '{name}' differs from the HDF5 file (shape {values.shape} "
                 f"against {want.shape})")
    points = np.array([grid.GetPoint(i)[:dimension] for i in range(n)])
    if not np.array_equal(points, expected["x"].reshape(n, dimension)):
        fail(f"{label}: the points differ from the HDF5 positions")
    return arrays


def main(xdmf):
    h5name = xdmf[: -len(".xdmf")] + ".h5"
    with h5py.File(h5name, "r") as f:
        dimension = int(f.attrs["dimension"])
        names = sorted(k for k in f["snapshots"] if not k.startswith("."))
        last = f["snapshots"][names[-1]]
        expected = {k: np.asarray(last[k]) for k in ("x", "v", "rho", "e", "p", "c", "h", "m",
                                                      "matter", "id")}
    readers = [("XDMF Reader", lambda: XDMFReader(FileNames=xdmf))]
    if dimension > 1:
        readers.append(("Xdmf3 Reader S", lambda: Xdmf3ReaderS(FileName=[xdmf])))
    for label, make in readers:
        arrays = compare(label, make(), names, expected, dimension)
    print(f"paraview check: {xdmf}: {len(names)} time steps, {len(expected['rho'])} particles, "
          f"arrays {sorted(arrays)}, read by {' and '.join(r[0] for r in readers)}: all equal "
          "to the HDF5 file")


if __name__ == "__main__":
    main(sys.argv[1])
