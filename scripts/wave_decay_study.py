#!/usr/bin/python3
"""Wave decay study (docs/wave_decay.md): how fast the SPH progressive wave loses height along the flume.

Runs the scenes of cases/wave_decay/ (piston generation only, no absorption, no drift correction,
2-period ramp, gauges every 0.5 m from 0.5 m to 3.5 m, far wall at 7.5 m) with `flume run`, one at a
time, and analyses each run:
- per gauge x, a window of incident wave only: from the end of the ramp's passage,
  t_ramp + x/c_g + margin, to the return of the far wall's reflection, (2 L - x)/c_g (or the end of
  the run), cut to whole periods;
- in that window the first-harmonic amplitude a1 (least-squares fit of c + a cos wt + b sin wt +
  second harmonic) and the mean crest-to-trough height (max - min per period);
- the generated amplitude from the paddle motion actually run (exchange.csv): the paddle's
  first-harmonic amplitude X1 times Biesel's transfer function, a_B = (H/S) X1 (Dean & Dalrymple
  1991, ch. 6: H/S = 2 (cosh 2kh - 1)/(sinh 2kh + 2kh));
- an exponential fit a1(x) = A0 exp(-kappa x) over the gauges;
- the decay rate a viscosity nu would give, kappa_nu = 2 nu k^2 / c_g (Lamb 1932, art. 348: the
  amplitude of a free wave decays in time at 2 nu k^2; over distance at that rate over c_g), with the
  artificial viscosity's equivalent nu = alpha h c0 / 8 in 2D (Monaghan 2005, Rep. Prog. Phys. 68,
  1703: nu = alpha h c / (2 (d + 2)), d = 2);
- with --vorticity, the spurious vorticity under the wave from 7 s reruns with snapshots.

A run whose manifest says "completed" or "failed" is not rerun; an interrupted or stopped one (or a
killed one with a periodic checkpoint) is resumed, so the study is resumable. --time-limit-s stops a
run with SIGTERM (the flume writes a checkpoint and its series) so that a partial run can be
analysed; gauges whose window holds less than one whole period are left out.

Usage:
  /usr/bin/python3 scripts/wave_decay_study.py [--flume build/flume] [--runs-dir runs/wave_decay]
      [--variants base,alpha0001,...] [--no-run] [--time-limit-s S]
      [--png docs/img/wave_decay.png] [--json RUNS_DIR/wave_decay_results.json]
Prints a markdown table of the results.
"""
import argparse
import json
import math
import os
import signal
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import linear_theory, read_csv, resolved_scene  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE_DIR = os.path.join(REPO, "cases", "wave_decay")
GRAVITY_M_S2 = 9.81

# The study's wave (all scenes): T = 1.3 s, H = 0.10 m, depth 0.325 m, raised-cosine ramp of 2 periods.
PERIOD_S = 1.3
HEIGHT_M = 0.10
DEPTH_M = 0.325
RAMP_S = 2.6
# Periods from the window's start for the same-age decay fit (the windows of the near gauges are longer).
SAME_AGE_PERIODS = 2
# Margin after the ramp's passage before a window opens (the front spreads by dispersion), in periods.
FRONT_MARGIN_PERIODS = 0.25

# (name, what changes from base): run in this order, most informative first.
VARIANTS = [
    ("base", "base: quadratic, h = 1.30 d0, alpha 0.01, delta-SPH 0.1, c0 = 10 sqrt(gh), CFL 0.2"),
    ("alpha0001", "artificial viscosity alpha 0.001"),
    ("continuity", "no delta-SPH (continuity only)"),
    ("wendland", "Wendland C2 kernel"),
    ("hcoef13", "quadratic, h_coef 1.3 (h = 1.84 d0)"),
    ("cfl04", "CFL 0.4"),
    ("best", "Wendland C2, h_coef 1.3, alpha 0.001, CFL 0.4"),
    ("best_hcoef16", "best with h_coef 1.6 (h = 2.26 d0)"),
    ("best_hcoef16_alpha001", "best_hcoef16 with alpha 0.01"),
    ("best_hcoef20", "best with h_coef 2.0 (h = 2.83 d0)"),
    ("h15cfl04", "base at H/d0 = 15, CFL 0.4"),
    ("best15", "best at H/d0 = 15"),
    ("dynamic", "dynamic boundary particles (3 layers)"),
    ("adami", "Adami walls, free slip (3 layers)"),
    ("mdbc", "mDBC walls, free slip (3 layers)"),
    ("laminar", "laminar viscosity nu = 1e-6 m^2/s (no artificial)"),
    ("c0x20", "c0 = 20 sqrt(gh)"),
    ("h20cfl04", "base at H/d0 = 20, CFL 0.4"),
    ("kgc_cfl04", "cfl04 with the kernel gradient correction"),
    ("kgc_hcoef16", "best_hcoef16_alpha001 with the kernel gradient correction"),
    ("wide_kernel_adami", "best_hcoef16_alpha001 with Adami walls, free slip"),
    ("wide_kernel_dynamic", "best_hcoef16_alpha001 with dynamic boundary particles (5 layers)"),
]


def scene_parameters(scene_path, flume=None):
    """The numbers the analysis needs from a scene: resolution, flume length, gauges, physics."""
    s = resolved_scene(scene_path, flume)
    phys = s["physics"]
    d0 = s["d0_m"]
    depth = phys["equation_of_state"]["depth_ref_m"] or DEPTH_M   # 0: the still-water depth
    visc = phys["viscosity"]
    return {
        "d0_m": d0,
        "end_time_s": s["end_time_s"],
        "flume_length_m": s["geometry"]["walls"][0]["points_m"][1][0],   # the floor's far end
        "gauges": [(p["name"], p["x_m"]) for p in s["probes"] if p["kind"] == "surface_elevation"],
        "kernel": phys["kernel"]["name"],
        "h_m": phys["kernel"]["h_coef"] * math.sqrt(2) * d0,
        "c0_m_s": phys["equation_of_state"]["c0_coef"] * math.sqrt(GRAVITY_M_S2 * depth),
        "viscosity": visc["name"],
        "alpha": visc.get("alpha", 0.0),
        "nu_m2_s": visc.get("nu_m2_s", 0.0),
        "density": phys["density"]["name"],
        "delta": phys["density"].get("delta", 0.0),
        "cfl": phys["time_integrator"]["cfl"],
    }


def equivalent_viscosity_m2_s(p):
    """The kinematic viscosity the scene's viscous term amounts to (artificial: Monaghan 2005, 2D)."""
    if p["viscosity"] == "artificial_viscosity":
        return p["alpha"] * p["h_m"] * p["c0_m_s"] / 8.0
    return p["nu_m2_s"]


def harmonic_coefficients(t, y, omega):
    """Least squares y = c + a1 cos wt + b1 sin wt + a2 cos 2wt + b2 sin 2wt: (c, a1, b1, a2, b2)."""
    A = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t),
                         np.cos(2 * omega * t), np.sin(2 * omega * t)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    return coef


def harmonic_fit(t, y, omega):
    """The amplitudes of w and 2w and the mean of harmonic_coefficients' fit."""
    coef = harmonic_coefficients(t, y, omega)
    return math.hypot(coef[1], coef[2]), math.hypot(coef[3], coef[4]), coef[0]


def whole_period_window(t0, t1, period_s):
    n = int(math.floor((t1 - t0) / period_s + 1e-9))
    return n, t0, t0 + n * period_s


def incident_window(t_last, x_m, flume_length_m, cg):
    """(periods, start, end) of fully ramped incident wave at x from the paddle: from the ramp's passage
    plus the front margin, t_ramp + x/c_g + margin, to the end of the run or the return of the far
    wall's reflection, (2 L - x)/c_g, cut to whole periods."""
    return whole_period_window(RAMP_S + x_m / cg + FRONT_MARGIN_PERIODS * PERIOD_S,
                               min(t_last, (2 * flume_length_m - x_m) / cg), PERIOD_S)


def generated_amplitude_m(exchange, theory, omega):
    """The far-field amplitude of the paddle motion run: its first harmonic after the ramp times Biesel's
    H/S (nan if less than a period follows the ramp)."""
    tx, x = exchange["t_s"], exchange["controller.paddle_x_m"]
    n, a, b = whole_period_window(RAMP_S, float(tx[-1]), PERIOD_S)
    sel = (tx >= a) & (tx <= b)
    return theory["c0_piston_H_over_S"] * harmonic_fit(tx[sel], x[sel], omega)[0] if n >= 1 else float("nan")


def run_variant(flume, name, runs_dir, threads, time_limit_s, scene_dir=SCENE_DIR):
    """Run (or resume) scene_dir/NAME.yaml unless its manifest says completed or failed; returns the status."""
    out = os.path.join(runs_dir, name)
    manifest_path = os.path.join(out, "manifest.json")
    status = None
    if os.path.exists(manifest_path):
        status = json.load(open(manifest_path)).get("status")
        if status in ("completed", "failed"):
            return status
    scene = os.path.join(scene_dir, name + ".yaml")
    # "running" is what a run killed without a checkpoint signal leaves; its periodic checkpoint resumes it.
    resumable = status in ("interrupted", "stopped") or (
        status == "running" and os.path.exists(os.path.join(out, "checkpoint.bin")))
    if resumable:
        cmd = [flume, "run", "--resume", out, "--threads", str(threads)]
    else:
        cmd = [flume, "run", scene, "--out", out, "--threads", str(threads), "--overwrite"]
    cmd = ["nice", "-n", "5"] + cmd
    print(f"[{os.path.basename(scene_dir)}] {' '.join(cmd)}", file=sys.stderr, flush=True)
    with open(out + ".log", "a") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            proc.wait(timeout=time_limit_s)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGTERM)  # the flume writes a checkpoint and its series
            proc.wait()
    return json.load(open(manifest_path)).get("status") if os.path.exists(manifest_path) else "absent"


def analyse(name, label, run_dir, scene_path, flume=None):
    p = scene_parameters(scene_path, flume)
    manifest = json.load(open(os.path.join(run_dir, "manifest.json")))
    probes = read_csv(os.path.join(run_dir, "probes.csv"))
    exchange = read_csv(os.path.join(run_dir, "exchange.csv"))
    omega = 2 * math.pi / PERIOD_S
    theory = linear_theory(PERIOD_S, DEPTH_M, HEIGHT_M, flume)
    cg, k = theory["group_velocity_m_per_s"], theory["k_per_m"]
    t = probes["t_s"]
    t_last = float(t[-1])

    # Generation: the paddle's first harmonic after the ramp, through Biesel.
    generated_amp_m = generated_amplitude_m(exchange, theory, omega)
    paddle_amp_m = generated_amp_m / theory["c0_piston_H_over_S"]

    # The paddle gauge (0.04 m in front of the moving paddle), from the end of the ramp to the return of
    # the reflection. Its evanescent part is in quadrature with the progressive one and adds < 0.2 % to
    # the amplitude there, so its a1 / a_B checks the generation.
    n_g, a_g, b_g = incident_window(t_last, 0.0, p["flume_length_m"], cg)
    sel = (t >= a_g) & (t <= b_g) & np.isfinite(probes["eta_paddle_m"])
    paddle_gauge_a1_m = harmonic_fit(t[sel], probes["eta_paddle_m"][sel], omega)[0] if n_g >= 1 else float("nan")

    gauges = []
    for gname, xg in p["gauges"]:
        col = gname + "_m"
        n, w0, w1 = incident_window(t_last, xg, p["flume_length_m"], cg)
        g = {"name": gname, "x_m": xg, "periods": n, "window_s": [round(w0, 3), round(w1, 3)]}
        if n >= 1 and col in probes:
            s = (t >= w0) & (t <= w1) & np.isfinite(probes[col])
            a1, a2, mean = harmonic_fit(t[s], probes[col][s], omega)
            heights = []
            for j in range(n):
                seg = (t >= w0 + j * PERIOD_S) & (t < w0 + (j + 1) * PERIOD_S) & np.isfinite(probes[col])
                heights.append(float(probes[col][seg].max() - probes[col][seg].min()))
            # The same age of wave at every gauge: the first two periods of the window only.
            n2 = min(n, SAME_AGE_PERIODS)
            s2 = s & (t <= w0 + n2 * PERIOD_S)
            a1_first = harmonic_fit(t[s2], probes[col][s2], omega)[0]
            g.update({"a1_m": a1, "a2_m": a2, "mean_m": mean, "crest_trough_m": float(np.mean(heights)),
                      "a1_first_periods_m": a1_first,
                      "a1_over_generated": a1 / generated_amp_m,
                      "crest_trough_over_target": float(np.mean(heights)) / HEIGHT_M})
        gauges.append(g)

    measured = [g for g in gauges if "a1_m" in g]
    fit = {}
    if len(measured) >= 2:
        xs = np.array([g["x_m"] for g in measured])
        ln_a = np.log([g["a1_m"] for g in measured])
        slope, intercept = np.polyfit(xs, ln_a, 1)
        slope_first = np.polyfit(xs, np.log([g["a1_first_periods_m"] for g in measured]), 1)[0]
        fit = {"kappa_per_m": -slope, "a0_over_generated": math.exp(intercept) / generated_amp_m,
               "kappa_first_periods_per_m": -slope_first,
               "loss_over_3m": 1 - math.exp(3 * slope),
               # the viscosity that would give this decay by kappa = 2 nu k^2 / c_g
               "nu_effective_m2_s": -slope * cg / (2 * k ** 2)}
    nu = equivalent_viscosity_m2_s(p)
    return {
        "name": name, "label": label, "status": manifest.get("status"),
        "simulated_s": manifest.get("simulated_s", t_last), "end_time_s": p["end_time_s"],
        "particles": manifest.get("particles"), "steps": manifest.get("steps"),
        "wall_s": manifest.get("wall_s"), "threads": manifest.get("threads"),
        "particle_steps_per_s": manifest.get("particle_steps_per_s"),
        "d0_m": p["d0_m"], "h_over_d0": HEIGHT_M / p["d0_m"],
        "paddle_amplitude_m": paddle_amp_m, "generated_amplitude_m": generated_amp_m,
        "paddle_gauge_a1_over_generated": paddle_gauge_a1_m / generated_amp_m,
        "gauges": gauges, "fit": fit,
        "viscosity_equivalent_nu_m2_s": nu,
        "kappa_viscous_theory_per_m": 2 * nu * k ** 2 / cg,
        "error": manifest.get("error"),
    }


VORTICITY_END_S = 7.0        # the vorticity runs stop before the reflection is back in the region below
VORTICITY_REGION_X_M = (0.3, 1.8)
VORTICITY_REGION_Z_M = (0.03, 0.24)   # above the floor's first cells, below the wave trough (0.275 m)
VORTICITY_CELL_M = 0.03       # cell of the velocity average: the same physical size at every d0


def vorticity_run(flume, name, runs_dir, threads):
    """The variant's scene for 7 s with a snapshot every second, in RUNS_DIR/NAME_snap (unless done)."""
    out = os.path.join(runs_dir, name + "_snap")
    manifest = os.path.join(out, "manifest.json")
    if os.path.exists(manifest) and json.load(open(manifest)).get("status") == "completed":
        return out
    scene = os.path.join(SCENE_DIR, name + ".yaml")
    cmd = ["nice", "-n", "5", flume, "run", scene, "--out", out, "--threads", str(threads), "--overwrite",
           "--set", f"end_time_s={VORTICITY_END_S}", "--set", "output.snapshot_interval_s=1.0"]
    print(f"[{os.path.basename(scene_dir)}] {' '.join(cmd)}", file=sys.stderr, flush=True)
    with open(out + ".log", "a") as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=False)
    return out


def vorticity_stats(snapshot_path):
    """Rms vorticity of the cell-averaged velocity and the particles' velocity fluctuation in the region.

    The wave of linear theory is irrotational; its strain rate is a omega k. Vorticity
    w_y = dw/dx - du/dz by central differences of the mean velocity in square cells of VORTICITY_CELL_M;
    the fluctuation is each particle's velocity minus its cell's mean (its kinetic energy relative to
    the region's whole kinetic energy)."""
    import h5py  # python3-h5py (scripts/setup.sh); only the vorticity check needs it
    with h5py.File(snapshot_path, "r") as f:
        t = float(f.attrs["time_s"])
        role, pos, vel = f["role"][:], f["geometry"][:], f["velocity"][:, :2]
    x0, x1 = VORTICITY_REGION_X_M
    fluid = (role == 0) & (pos[:, 0] > x0) & (pos[:, 0] < x1)
    pos, vel = pos[fluid], vel[fluid]
    ix = np.floor((pos[:, 0] - x0) / VORTICITY_CELL_M).astype(int)
    iz = np.floor(pos[:, 1] / VORTICITY_CELL_M).astype(int)
    nx, nz = ix.max() + 1, iz.max() + 1
    key = ix * nz + iz
    cells, inverse, count = np.unique(key, return_inverse=True, return_counts=True)
    mean = np.zeros((len(cells), 2))
    np.add.at(mean, inverse, vel)
    mean /= count[:, None]
    fluct = vel - mean[inverse]
    grid = np.full((nx, nz, 2), np.nan)
    grid[cells // nz, cells % nz] = mean
    dw_dx = (grid[2:, 1:-1, 1] - grid[:-2, 1:-1, 1]) / (2 * VORTICITY_CELL_M)
    du_dz = (grid[1:-1, 2:, 0] - grid[1:-1, :-2, 0]) / (2 * VORTICITY_CELL_M)
    z_centre = (np.arange(1, nz - 1) + 0.5) * VORTICITY_CELL_M
    rows = (z_centre > VORTICITY_REGION_Z_M[0]) & (z_centre < VORTICITY_REGION_Z_M[1])
    omega_y = (dw_dx - du_dz)[:, rows]
    return {"t_s": t, "rms_vorticity_per_s": float(np.sqrt(np.nanmean(omega_y ** 2))),
            "fluctuation_ke_fraction": float(np.sum(fluct ** 2) / np.sum(vel ** 2))}


def vorticity_check(flume, names, runs_dir, threads):
    k = linear_theory(PERIOD_S, DEPTH_M, HEIGHT_M, flume)["k_per_m"]
    strain_rate = HEIGHT_M / 2 * (2 * math.pi / PERIOD_S) * k
    rows = []
    for name in names:
        out = vorticity_run(flume, name, runs_dir, threads)
        for i in (6, 7):
            snap = os.path.join(out, "snapshots", f"particles_{i:06d}.h5")
            if os.path.exists(snap):
                rows.append(dict(name=name, **vorticity_stats(snap)))
    print(f"\nVorticity in x = {VORTICITY_REGION_X_M} m, z = {VORTICITY_REGION_Z_M} m "
          f"(cells {VORTICITY_CELL_M} m); the wave's strain rate a omega k = {strain_rate:.3f} 1/s\n")
    print("| variant | t s | rms vorticity 1/s | / (a omega k) | particle fluctuation KE / KE |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['name']} | {r['t_s']:.1f} | {r['rms_vorticity_per_s']:.3f} | "
              f"{r['rms_vorticity_per_s'] / strain_rate:.2f} | {100 * r['fluctuation_ke_fraction']:.1f} % |")
    return rows


def markdown_table(results):
    xs = sorted({g["x_m"] for r in results for g in r["gauges"]})
    head = ["variant", "particles", "steps", "wall s (1 thread)", "a_B/a_target", "a1/a_B paddle gauge"] + \
        [f"a1/a_B {x:g} m" for x in xs] + ["H_ct/H at 3.5 m", "kappa 1/m", "kappa 2 periods 1/m", "loss over 3 m",
                                          "A0/a_B", "kappa_nu theory 1/m", "nu_eff / nu_scheme"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in results:
        by_x = {g["x_m"]: g for g in r["gauges"]}
        cells = [r["name"] + ("" if r["status"] == "completed" else f" ({r['status']} at {r['simulated_s']:.1f} s)"),
                 f"{r['particles']}", f"{r['steps']}", f"{r['wall_s']:.0f}" if r["wall_s"] else "-",
                 f"{r['generated_amplitude_m'] / (HEIGHT_M / 2):.3f}",
                 f"{r['paddle_gauge_a1_over_generated']:.3f}"]
        for x in xs:
            g = by_x.get(x, {})
            cells.append(f"{g['a1_over_generated']:.3f} ({g['periods']})" if "a1_m" in g else "-")
        last = by_x.get(max(xs), {})
        cells.append(f"{last['crest_trough_over_target']:.3f}" if "crest_trough_m" in last else "-")
        f = r["fit"]
        cells += [f"{f['kappa_per_m']:.4f}" if f else "-", f"{f['kappa_first_periods_per_m']:.4f}" if f else "-",
                  f"{100 * f['loss_over_3m']:.1f} %" if f else "-",
                  f"{f['a0_over_generated']:.3f}" if f else "-", f"{r['kappa_viscous_theory_per_m']:.4f}",
                  f"{f['nu_effective_m2_s'] / r['viscosity_equivalent_nu_m2_s']:.0f}" if f else "-"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(results, png):
    fig, axes = plt.subplots(1, 2, figsize=(13, 7.5))
    colours = plt.cm.tab20(np.linspace(0, 1, 20))
    for i, r in enumerate(results):
        m = [g for g in r["gauges"] if "a1_m" in g]
        if not m:
            continue
        x = [g["x_m"] for g in m]
        style = "o-" if i < 10 else "s--"   # tab20 pairs similar hues: alternate markers past ten
        line, = axes[0].plot(x, [g["a1_over_generated"] for g in m], style, color=colours[(2 * i) % 20 + i // 10],
                             label=f"{r['name']}: {r['label']}")
        axes[1].plot(x, [g["crest_trough_over_target"] for g in m], style, color=line.get_color(), label=r["name"])
    base = next((r for r in results if r["name"] == "base"), None)
    if base:
        xx = np.linspace(0, 3.5, 50)
        axes[0].plot(xx, np.exp(-base["kappa_viscous_theory_per_m"] * xx), "k--",
                     label="base, viscous theory exp(-2 nu k^2 x/c_g), nu = alpha h c0/8")
    for ax in axes:
        ax.axhspan(0.9, 1.1, color="0.9", zorder=0)
        ax.set_xlabel("distance from the paddle x [m]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("first-harmonic amplitude a1 / Biesel a_B of the paddle motion run")
    axes[1].set_ylabel("mean crest-to-trough height / H = 0.10 m")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=8)
    axes[0].set_title("SPH wave decay, T = 1.3 s, H = 0.10 m, h = 0.325 m (grey: +-10 %)")
    axes[1].set_title("crest-to-trough height (includes the harmonics)")
    fig.tight_layout(rect=(0, 0.22, 1, 1))
    os.makedirs(os.path.dirname(os.path.abspath(png)), exist_ok=True)
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flume", default=os.path.join(REPO, "build", "flume"))
    ap.add_argument("--runs-dir", default=os.path.join("runs", "wave_decay"))
    ap.add_argument("--variants", default=",".join(v[0] for v in VARIANTS))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--no-run", action="store_true", help="only analyse the runs that exist")
    ap.add_argument("--time-limit-s", type=float, default=None, help="stop each run after this wall time")
    ap.add_argument("--vorticity", default="", help="variants to rerun for 7 s with snapshots and check "
                    "for spurious vorticity (comma-separated; needs python3-h5py)")
    ap.add_argument("--png", default=os.path.join(REPO, "docs", "img", "wave_decay.png"))
    ap.add_argument("--json", default=None, help="results JSON (default RUNS_DIR/wave_decay_results.json)")
    args = ap.parse_args()
    labels = dict(VARIANTS)
    names = [n for n in args.variants.split(",") if n]
    unknown = [n for n in names if n not in labels]
    if unknown:
        raise SystemExit(f"--variants: unknown {unknown}; expected some of {list(labels)}")
    os.makedirs(args.runs_dir, exist_ok=True)
    json_path = args.json or os.path.join(args.runs_dir, "wave_decay_results.json")
    results = []
    for name in names:
        scene = os.path.join(SCENE_DIR, name + ".yaml")
        if not os.path.exists(scene):
            print(f"[wave_decay] {name}: no scene {scene}, skipped", file=sys.stderr)
            continue
        if not args.no_run:
            run_variant(args.flume, name, args.runs_dir, args.threads, args.time_limit_s)
        run_dir = os.path.join(args.runs_dir, name)
        if not os.path.exists(os.path.join(run_dir, "probes.csv")):
            continue
        results.append(analyse(name, labels[name], run_dir, scene, args.flume))
    with open(json_path, "w") as f:
        json.dump(results, f, indent=1)
    plot(results, args.png)
    print(markdown_table(results))
    if args.vorticity:
        vort = vorticity_check(args.flume, [n for n in args.vorticity.split(",") if n], args.runs_dir, args.threads)
        with open(os.path.splitext(json_path)[0] + "_vorticity.json", "w") as f:
            json.dump(vort, f, indent=1)


if __name__ == "__main__":
    main()
