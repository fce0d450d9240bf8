"""Shared by the analysis scripts: reading a run's CSV series, the scene and the wave theory as flume has them.

read_csv(path): {column name: numpy array}, rows of the wrong length dropped (a killed run may
leave a short last line). resolved_scene(scene_path, flume=None): the scene as flume loads it, every
default filled in (`flume check SCENE --resolved --json`). linear_theory(period_s, depth_m, height_m,
flume=None): `flume theory` of a regular wave (k, L, kh, c, c_g, the piston's H/S, Stokes' second
harmonic; docs/theory.md). set_arguments(settings): flume's `--set KEY=VALUE ...` arguments for a
list of KEY=VALUE settings. flume defaults to build/flume of this repository.
"""
import csv
import functools
import json
import os
import shutil
import subprocess

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def default_flume():
    """The build tree's flume beside these scripts, or (installed scripts) the flume on PATH."""
    built = os.path.join(REPO, "build", "flume")
    return built if os.path.exists(built) else (shutil.which("flume") or built)


def resolved_scene(scene_path, flume=None):
    """The scene as flume loads it, every default filled in (`flume check --resolved --json`)."""
    out = subprocess.run([flume or default_flume(), "check", scene_path, "--resolved", "--json"],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


@functools.lru_cache(maxsize=None)
def linear_theory(period_s, depth_m, height_m, flume=None):
    """`flume theory` of a regular wave as a dict (its keys: k_per_m, wavelength_m, kh,
    group_velocity_m_per_s, c0_piston_H_over_S, stroke_m, stokes_second_harmonic_m, ...)."""
    out = subprocess.run([flume or default_flume(), "theory", "--period-s", repr(float(period_s)),
                          "--depth-m", repr(float(depth_m)), "--height-m", repr(float(height_m))],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def set_arguments(settings):
    """["--set", s1, "--set", s2, ...] for flume run / check."""
    return [arg for kv in settings for arg in ("--set", kv)]


def read_csv(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if len(r) == len(header)]
    data = np.array(rows, dtype=float) if rows else np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}
