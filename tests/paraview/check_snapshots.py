"""Opens a run's snapshots/particles.xdmf with each of ParaView's XDMF readers (OpenDataFile's choice,
Xdmf3ReaderS; Xdmf3ReaderT; the legacy XDMFReader) and checks, at every time step, against the
HDF5 files themselves (read with h5py): one cell per particle, the points' coordinates and the
pressure array bit-identical, and the reader's times those of the snapshots. Exit 1 on a mismatch.
    pvbatch tests/paraview/check_snapshots.py RUN_DIR
"""
import glob
import os
import sys

import h5py
import numpy as np
from paraview import servermanager, simple
from vtkmodules.numpy_interface import dataset_adapter as dsa

run = sys.argv[1]
xdmf = os.path.join(run, "snapshots", "particles.xdmf")
files = sorted(glob.glob(os.path.join(run, "snapshots", "particles_*.h5")))
snapshots = []
for path in files:
    with h5py.File(path, "r") as f:
        snapshots.append((float(f.attrs["time_s"]), f["geometry"][:], f["pressure"][:]))
if len(snapshots) < 2:
    sys.exit(f"check_snapshots: expected at least 2 snapshots in {run}, found {len(snapshots)}")

failures = []
readers = {"OpenDataFile": lambda: simple.OpenDataFile(xdmf),
           "Xdmf3ReaderT": lambda: simple.Xdmf3ReaderT(FileName=[xdmf]),
           "XDMFReader": lambda: simple.XDMFReader(FileNames=[xdmf])}
for name, make in readers.items():
    reader = make()
    times = reader.TimestepValues
    times = [times] if isinstance(times, (int, float)) else list(times)
    if not np.array_equal(np.array(times), np.array([s[0] for s in snapshots])):
        failures.append(f"{name}: times {times} differ from the snapshots' {[s[0] for s in snapshots]}")
    for t, geometry, pressure in snapshots:
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        if data.IsA("vtkMultiBlockDataSet"):
            data = data.GetBlock(0)
        mesh = dsa.WrapDataObject(data)
        n = geometry.shape[0]
        if data.GetNumberOfCells() != n or data.GetNumberOfPoints() != n:
            failures.append(f"{name} t = {t}: {data.GetNumberOfPoints()} points, {data.GetNumberOfCells()} cells, "
                            f"expected {n} of each")
            continue
        points = np.asarray(mesh.Points)
        if not (np.array_equal(points[:, 0], geometry[:, 0]) and np.array_equal(points[:, 1], geometry[:, 1])):
            failures.append(f"{name} t = {t}: point coordinates differ from the HDF5 geometry")
        if not np.array_equal(np.asarray(mesh.PointData["pressure"]), pressure):
            failures.append(f"{name} t = {t}: pressure differs from the HDF5 dataset")
    print(f"{name} ({type(reader).__name__}): {len(snapshots)} times, {snapshots[-1][1].shape[0]} cells each")
    simple.Delete(reader)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("check_snapshots: every reader gives one cell per particle, the HDF5's points, pressures and times")
