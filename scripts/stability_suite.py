#!/usr/bin/python3
"""Run the stability suite (cases/stability/*.yaml) with `flume run` and plot each run.

usage: scripts/stability_suite.py [--flume build/flume] [--out-root runs/stability]
                                  [--threads 2] [--only NAME ...] [--d0-m D ...] [--plot-only]
                                  [--set KEY.PATH=VALUE ...] [--suffix S] [--img-dir docs/img]
                                  [--plot-run NAME=RUN_DIR ...]

For each scene (with --d0-m, for each scene and spacing, run as NAME_d0_D with `--set d0_m=D`):
`flume run SCENE --out OUT_ROOT/NAME --overwrite --quiet [--set ...]`, then reads
OUT_ROOT/NAME/diagnostics.csv (and exchange.csv when the scene has a controller) and writes
IMG_DIR/stability_NAME.png with four panels: mechanical energy E_kin + E_pot relative to its
initial value, fluid mass relative to the initial one, the density range rho_min..rho_max / rho0,
and the paddle position X(t) (none without a controller). Prints one summary line per scene (wall
time, final t, energy change, mass change, density range, lost and in-wall particles) for
docs/stability.md. A run that stops early (monitor trip, exit code != 0) is reported with its exit
code and the last lines of its output, and its plot covers what it wrote.

--set passes scene settings to every run (e.g. physics.walls.name=mdbc_walls, the suite with another
wall model); --suffix appends S to every run and plot name (NAME_d0_DS), so that such a sweep does not
overwrite the shipped plots.

--plot-run NAME=RUN_DIR plots a run made elsewhere (e.g. the long semi-infinite flume run of
cases/semi_infinite_flume/sph.yaml) the same way into docs/img/stability_NAME.png, and runs nothing.
"""
import argparse
import csv
import glob
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import set_arguments  # noqa: E402

RHO0_KG_M3 = 1000.0   # the scenes' reference density (equation_of_state default)


def read_columns(path):
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    body = [r for r in body if len(r) == len(header)]   # a killed run may leave a short last line
    return {h: [float(r[i]) for r in body] for i, h in enumerate(header)}


def column(cols, prefix):
    for name in cols:
        if name.startswith(prefix):
            return cols[name]
    return None


def plot_run(name, run_dir, png):
    diag = read_columns(os.path.join(run_dir, "diagnostics.csv"))
    if not diag or not diag.get("t_s"):
        return None
    t = diag["t_s"]
    ke = column(diag, "kinetic_energy")
    pe = column(diag, "potential_energy")
    mass = column(diag, "fluid_mass")
    rho_lo = column(diag, "rho_min")
    rho_hi = column(diag, "rho_max")
    energy = [k + p for k, p in zip(ke, pe)]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t, [e - energy[0] for e in energy], lw=0.9, label="E - E(0)")
    ax[0].plot(t, ke, lw=0.8, label="E_kin")
    ax[0].set_ylabel("energy [J/m]")
    ax[0].legend(fontsize=7)
    ax[1].plot(t, [m / mass[0] - 1.0 for m in mass], lw=0.9)
    ax[1].set_ylabel("mass / mass(0) - 1")
    ax[2].plot(t, [r / RHO0_KG_M3 for r in rho_lo], lw=0.9, label="min")
    ax[2].plot(t, [r / RHO0_KG_M3 for r in rho_hi], lw=0.9, label="max")
    for bound in (0.8, 1.25):
        ax[2].axhline(bound, color="r", lw=0.6, ls="--")
    ax[2].set_ylabel("rho / rho0")
    ax[2].legend(fontsize=7)
    exchange = os.path.join(run_dir, "exchange.csv")
    if os.path.exists(exchange):
        ex = read_columns(exchange)
        x = column(ex, "controller.paddle_x_m")
        if x is not None:
            ax[3].plot(ex["t_s"], x, lw=0.9)
    ax[3].set_ylabel("paddle X [m]")
    ax[3].set_xlabel("t [s]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle(f"stability: {name}", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)
    lost = column(diag, "particles_lost")
    walls = column(diag, "particles_in_walls")
    return {
        "t_end_s": t[-1],
        "dE_J_m": energy[-1] - energy[0],
        "dE_max_J_m": max(e - energy[0] for e in energy),
        "mass_rel": mass[-1] / mass[0] - 1.0,
        "rho_min": min(rho_lo) / RHO0_KG_M3,
        "rho_max": max(rho_hi) / RHO0_KG_M3,
        "lost": max(lost),
        "in_walls": max(walls),
    }


def summary_line(name, status, wall_s, summary):
    return (f"{name}: {status}, wall {wall_s:.0f} s, t_end {summary['t_end_s']:.3f} s, "
            f"E(end)-E(0) {summary['dE_J_m']:.3f} J/m (max {summary['dE_max_J_m']:.3f}), "
            f"mass rel. change {summary['mass_rel']:.1e}, rho/rho0 {summary['rho_min']:.3f}.."
            f"{summary['rho_max']:.3f}, lost {summary['lost']:.0f}, in walls {summary['in_walls']:.0f}")


def plot_runs(specs, img):
    failed = 0
    for spec in specs:
        name, sep, run_dir = spec.partition("=")
        if not sep or not name or not run_dir:
            sys.exit(f"--plot-run: expected NAME=RUN_DIR, got '{spec}'")
        os.makedirs(img, exist_ok=True)
        summary = plot_run(name, run_dir, os.path.join(img, f"stability_{name}.png"))
        if summary is None:
            print(f"{name}: no diagnostics in {run_dir}")
            failed += 1
            continue
        print(summary_line(name, "plotted", 0.0, summary))
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--flume", default=os.path.join(root, "build", "flume"))
    ap.add_argument("--out-root", default=os.path.join(root, "runs", "stability"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None, help="scene names (file stems) to run")
    ap.add_argument("--plot-only", action="store_true", help="plot existing runs, run nothing")
    ap.add_argument("--d0-m", type=float, nargs="*", default=None,
                    help="run each scene at these particle spacings (scene copies in OUT_ROOT, runs and "
                         "plots named NAME_d0_D)")
    ap.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY.PATH=VALUE",
                    help="a scene setting passed to every `flume run` (repeatable)")
    ap.add_argument("--suffix", default="", help="appended to every run and plot name")
    ap.add_argument("--img-dir", default=os.path.join(root, "docs", "img"), help="where the plots go")
    ap.add_argument("--plot-run", nargs="*", default=None, metavar="NAME=RUN_DIR",
                    help="plot these run folders (any scene) and run nothing")
    a = ap.parse_args()
    if a.plot_run:
        return plot_runs(a.plot_run, a.img_dir)
    scenes = sorted(glob.glob(os.path.join(root, "cases", "stability", "*.yaml")))
    if a.only:
        scenes = [s for s in scenes if os.path.splitext(os.path.basename(s))[0] in a.only]
    if not scenes:
        sys.exit("no scene selected")
    img = a.img_dir
    os.makedirs(img, exist_ok=True)
    failed = 0
    jobs = []
    for scene in scenes:
        stem = os.path.splitext(os.path.basename(scene))[0]
        if not a.d0_m:
            jobs.append((stem + a.suffix, scene, []))
            continue
        for d0 in a.d0_m:
            jobs.append((f"{stem}_d0_{d0:g}{a.suffix}", scene, [f"d0_m={d0!r}"]))
    for name, scene, d0_setting in jobs:
        run_dir = os.path.join(a.out_root, name)
        wall_s, rc, tail = 0.0, 0, ""
        if not a.plot_only:
            os.makedirs(a.out_root, exist_ok=True)
            cmd = [a.flume, "run", scene, "--out", run_dir, "--overwrite", "--quiet",
                   "--threads", str(a.threads), *set_arguments(d0_setting + a.settings)]
            t0 = time.monotonic()
            proc = subprocess.run(cmd, capture_output=True, text=True)
            wall_s = time.monotonic() - t0
            rc = proc.returncode
            tail = "\n".join((proc.stdout + proc.stderr).strip().splitlines()[-12:])
        summary = plot_run(name, run_dir, os.path.join(img, f"stability_{name}.png"))
        status = "plotted" if a.plot_only else ("ok" if rc == 0 else f"exit {rc}")
        if summary is None:
            print(f"{name}: {status}, no diagnostics written\n{tail}")
            failed += 1
            continue
        print(summary_line(name, status, wall_s, summary))
        if rc != 0:
            print(tail)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
