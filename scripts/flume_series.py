"""Shared by the analysis scripts: reading a run's CSV series, and the linear wave theory they need.

read_csv(path): {column name: numpy array}, rows of the wrong length dropped (a killed run may
leave a short last line). scene_with_d0(scene, d0_m, path): a copy of a scene with its top-level
`d0_m:` line set (the resolution studies). wave_number_per_m, biesel_height_over_stroke: the dispersion relation
omega^2 = g k tanh(kh) (Newton from the deep-water value) and the piston transfer function
H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (Dean & Dalrymple 1991, ch. 6).
resolved_scene(scene_path, flume=None): the scene as flume loads it, every default filled in
(`flume check SCENE --resolved --json`; flume defaults to build/flume of this repository).
"""
import csv
import json
import math
import os
import subprocess

import numpy as np

GRAVITY_M_S2 = 9.81
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def resolved_scene(scene_path, flume=None):
    """The scene as flume loads it, every default filled in (`flume check --resolved --json`)."""
    flume = flume or os.path.join(REPO, "build", "flume")
    out = subprocess.run([flume, "check", scene_path, "--resolved", "--json"], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout)


def read_csv(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if len(r) == len(header)]
    data = np.array(rows, dtype=float) if rows else np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def scene_with_d0(scene, d0_m, path):
    with open(scene) as f:
        lines = f.read().splitlines()
    hits = [i for i, line in enumerate(lines) if line.startswith("d0_m:")]
    if len(hits) != 1:
        raise SystemExit(f"{scene}: expected one top-level 'd0_m:' line, found {len(hits)}")
    lines[hits[0]] = f"d0_m: {d0_m}"
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def wave_number_per_m(period_s, depth_m, g=GRAVITY_M_S2):
    omega = 2 * math.pi / period_s
    k = omega ** 2 / g
    for _ in range(60):
        f = g * k * math.tanh(k * depth_m) - omega ** 2
        df = g * math.tanh(k * depth_m) + g * k * depth_m / math.cosh(k * depth_m) ** 2
        k -= f / df
    return k


def biesel_height_over_stroke(period_s, depth_m, g=GRAVITY_M_S2):
    kh2 = 2 * wave_number_per_m(period_s, depth_m, g) * depth_m
    return 2 * (math.cosh(kh2) - 1) / (math.sinh(kh2) + kh2)
