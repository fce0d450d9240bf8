#!/usr/bin/python3
"""How far the fluid particles of a run have moved: the spurious motion of a fluid that should rest.

usage: scripts/particle_drift.py RUN_DIR [--from-s T0] [--json FILE] [--flume build/flume]

Reads the particle snapshots of RUN_DIR (snapshots/particles_*.h5, written every
output.snapshot_interval_s), matches the fluid particles of the first snapshot at or after T0
(default: the first snapshot) with those of every later one by particle id, and prints per snapshot
the displacement |r(t) - r(T0)| in units of d0 (the run's manifest): its mean, median, 90th
percentile and largest value, and the mean over the particles that started within 3 d0 of the
highest fluid particle (the free surface) and over the rest. d0 is that of the run's scene
(RUN_DIR/scene.yaml, read through `flume check --resolved --json`). With --json the same rows go to FILE.
Lost particles stay in the snapshots where they left the domain and are counted like the rest.
Used by cases/still_water/README.md: still water in a closed tank should not drift.
"""
import argparse
import glob
import json
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import resolved_scene  # noqa: E402


def fluid_positions(path):
    """(time, ids, positions) of the fluid particles of a snapshot, sorted by id."""
    with h5py.File(path, "r") as f:
        fluid = f["role"][:] == 0
        ids = f["id"][:][fluid]
        xy = f["geometry"][:][fluid]
        t = float(f.attrs["time_s"])
    order = np.argsort(ids)
    return t, ids[order], xy[order]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--from-s", type=float, default=None, help="reference snapshot: the first at or after this time")
    ap.add_argument("--json", default=None)
    ap.add_argument("--flume", default=None, help="the flume binary (default: build/flume of this repository)")
    args = ap.parse_args()

    files = sorted(glob.glob(os.path.join(args.run_dir, "snapshots", "particles_*.h5")))
    if len(files) < 2:
        raise SystemExit(f"{args.run_dir}: expected at least two snapshots in snapshots/particles_*.h5, found {len(files)}")
    d0 = float(resolved_scene(os.path.join(args.run_dir, "scene.yaml"), args.flume)["d0_m"])
    snaps = [fluid_positions(p) for p in files]
    start = 0
    if args.from_s is not None:
        later = [i for i, s in enumerate(snaps) if s[0] >= args.from_s - 1e-9]
        if not later:
            raise SystemExit(f"--from-s {args.from_s}: no snapshot at or after it (last at {snaps[-1][0]} s)")
        start = later[0]
    t0, ids0, r0 = snaps[start]
    surface = r0[:, 1] > r0[:, 1].max() - 3 * d0
    rows = []
    print(f"{args.run_dir}: {len(ids0)} fluid particles, d0 = {d0:g} m, from t = {t0:g} s")
    print("t [s]   mean   median  p90    max    (surface / rest)  [d0]")
    for t, ids, r in snaps[start + 1:]:
        if len(ids) != len(ids0) or not np.array_equal(ids, ids0):
            raise SystemExit(f"snapshot at t = {t} s: fluid particle ids differ from t = {t0} s")
        d = np.hypot(*(r - r0).T) / d0
        row = {"t_s": t, "mean_d0": float(d.mean()), "median_d0": float(np.median(d)),
               "p90_d0": float(np.percentile(d, 90)), "max_d0": float(d.max()),
               "surface_mean_d0": float(d[surface].mean()), "rest_mean_d0": float(d[~surface].mean())}
        rows.append(row)
        print(f"{t:6.2f}  {row['mean_d0']:.3f}  {row['median_d0']:.3f}   {row['p90_d0']:.3f}  {row['max_d0']:.3f}  "
              f"({row['surface_mean_d0']:.3f} / {row['rest_mean_d0']:.3f})")
    if args.json:
        with open(args.json + ".tmp", "w") as f:
            json.dump({"run": args.run_dir, "d0_m": d0, "from_s": t0, "rows": rows}, f, indent=1)
        os.replace(args.json + ".tmp", args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
