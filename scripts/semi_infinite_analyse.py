#!/usr/bin/python3
"""Semi-infinite flume acceptance (issue 4) from `flume run` folders of cases/semi_infinite_flume.

For each run: the incident wave height at the mid-flume gauges (Mansard & Funke over G1-G3, by
`flume reflection` in windows of two periods sliding by one period), the paddle's mean position
(running mean over one period) and its stroke (peak to peak), and the verdict against the targets:
after the first reflection is back at the paddle (t >= --from-s, default 10 s), the incident height
stays within 10 % of the target over at least 20 periods, and the paddle's mean position within 5 %
of its stroke. A second run (e.g. absorption off) is drawn for contrast. With --paddle-only the
incident height is skipped: for a `flume replay` folder, which has the paddle's record only.

Usage:
  /usr/bin/python3 scripts/semi_infinite_analyse.py RUN_DIR [--contrast RUN_DIR] [--flume build/flume]
      [--period-s 1.3] [--target-height-m 0.10] [--from-s 10] [--png PNG]
      [--paddle-only] [--stride-periods 1] [--title TEXT]
Writes the PNG (default RUN_DIR/semi_infinite_acceptance.png; the docs' figure is made with --png
docs/img/semi_infinite_sph.png, cases/semi_infinite_flume/README.md) and
RUN_DIR/semi_infinite_acceptance.json, and prints the verdict.
"""
import argparse
import json
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import linear_theory, read_csv  # noqa: E402


def incident_height(flume, run_dir, period_s, t0, t1):
    out = subprocess.run([flume, "reflection", run_dir, "--period-s", str(period_s), "--from-s", str(t0),
                          "--to-s", str(t1)], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"flume reflection {run_dir} [{t0}, {t1}]: {out.stderr.strip()}")
    r = json.loads(out.stdout)
    return r["incident_height_m"], r["reflection_coefficient"]


def piston_stroke_m(flume, height_m, period_s, depth_m):
    """Nominal stroke S of the piston for a wave of height H (Biesel transfer function, `flume theory`)."""
    return linear_theory(period_s, depth_m, height_m, flume)["stroke_m"]


def paddle_mean(run_dir, period_s):
    """The paddle record and its running mean over one period (the exchange has every fluid step)."""
    exchange = read_csv(os.path.join(run_dir, "exchange.csv"))
    t_x, x = exchange["t_s"], exchange["controller.paddle_x_m"]
    grid = np.arange(t_x[0], t_x[-1], period_s / 100.0)
    xg = np.interp(grid, t_x, x)
    n = 100
    mean = np.convolve(xg, np.ones(n) / n, mode="valid")
    return (grid[n // 2: n // 2 + len(mean)], mean), (t_x, x)


def analyse(flume, run_dir, period_s, target_m, from_s, depth_m, paddle_only=False, stride_periods=1):
    (t_mean, mean), (t_x, x) = paddle_mean(run_dir, period_s)
    t_end = t_x[-1]
    windows = []
    if not paddle_only:
        t_end = read_csv(os.path.join(run_dir, "probes.csv"))["t_s"][-1]
        for t0 in np.arange(0.0, t_end - 2 * period_s + 1e-9, stride_periods * period_s):
            h, refl = incident_height(flume, run_dir, period_s, t0, t0 + 2 * period_s)
            windows.append((t0 + period_s, h, refl))
    windows = np.array(windows).reshape(-1, 3)
    after = t_mean >= from_s
    after_x = (t_x >= from_s)
    observed_stroke = float(x[after_x].max() - x[after_x].min()) if after_x.any() else float("nan")
    stroke = float(piston_stroke_m(flume, target_m, period_s, depth_m))
    periods = (t_end - from_s) / period_s
    max_mean = float(np.abs(mean[after]).max()) if after.any() else float("nan")
    result = {
        "run": run_dir,
        "period_s": period_s,
        "target_height_m": target_m,
        "from_s": from_s,
        "to_s": float(t_end),
        "periods_after_from": periods,
        "paddle_stroke_m": stroke,
        "paddle_stroke_definition": "nominal piston stroke S = H / (H/S)_Biesel for the target wave",
        "paddle_observed_peak_to_peak_m": observed_stroke,
        "paddle_mean_abs_max_m": max_mean,
        "paddle_mean_abs_max_at_s": float(t_mean[after][np.argmax(np.abs(mean[after]))]) if after.any() else None,
        "paddle_mean_over_stroke": max_mean / stroke if stroke > 0 else None,
    }
    if not paddle_only:
        w_after = windows[:, 0] - period_s >= from_s
        deviation = np.abs(windows[w_after, 1] / target_m - 1.0) if w_after.any() else np.array([np.nan])
        result["incident_height_m_min"] = float(windows[w_after, 1].min()) if w_after.any() else None
        result["incident_height_m_max"] = float(windows[w_after, 1].max()) if w_after.any() else None
        result["incident_height_max_deviation"] = float(deviation.max())
        result["height_within_10_percent"] = bool(deviation.max() <= 0.10)
    # The record ends one probe interval before the end time: allow 0.01 periods for that.
    result["at_least_20_periods"] = bool(periods >= 20.0 - 0.01)
    result["paddle_mean_within_5_percent"] = bool(stroke > 0 and max_mean <= 0.05 * stroke)
    return result, windows, (t_mean, mean), (t_x, x)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("--contrast")
    p.add_argument("--flume", default="build/flume")
    p.add_argument("--period-s", type=float, default=1.3)
    p.add_argument("--target-height-m", type=float, default=0.10)
    p.add_argument("--from-s", type=float, default=10.0)
    p.add_argument("--depth-m", type=float, default=0.325)
    p.add_argument("--png", help="the figure (default RUN_DIR/semi_infinite_acceptance.png)")
    p.add_argument("--paddle-only", action="store_true",
                   help="skip the incident height (a `flume replay` folder has no probes)")
    p.add_argument("--stride-periods", type=int, default=1,
                   help="periods between the starts of the two-period windows (1: every period)")
    p.add_argument("--title", default="Semi-infinite flume in SPH (H/d0 = 10): absorbing piston against a reflecting wall")
    a = p.parse_args()
    png = a.png or os.path.join(a.run, "semi_infinite_acceptance.png")

    runs = [(a.run, "absorption on")] + ([(a.contrast, "absorption off")] if a.contrast else [])
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for run_dir, label in runs:
        result, windows, (t_mean, mean), (t_x, x) = analyse(a.flume, run_dir, a.period_s, a.target_height_m, a.from_s,
                                                           a.depth_m, a.paddle_only, a.stride_periods)
        with open(os.path.join(run_dir, "semi_infinite_acceptance.json"), "w") as f:
            json.dump(result, f, indent=2)
        print(json.dumps(result, indent=2))
        if len(windows):
            ax[0].plot(windows[:, 0], windows[:, 1], "o-", ms=3, label=f"{label}: incident H (Mansard & Funke, G1-G3)")
        ax[1].plot(t_x, x, lw=0.5, alpha=0.5, label=f"{label}: paddle X")
        ax[1].plot(t_mean, mean, lw=1.5, label=f"{label}: mean over one period")
    h = a.target_height_m
    ax[0].axhspan(0.9 * h, 1.1 * h, color="g", alpha=0.15, label="target +-10 %")
    ax[0].axvline(a.from_s, color="k", ls=":", lw=1)
    ax[1].axvline(a.from_s, color="k", ls=":", lw=1)
    ax[0].set_ylabel("incident wave height [m]")
    ax[1].set_ylabel("paddle position [m]")
    ax[1].set_xlabel("t [s]")
    ax[0].legend(fontsize=8)
    ax[1].legend(fontsize=8)
    ax[0].set_title(a.title)
    os.makedirs(os.path.dirname(png) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


if __name__ == "__main__":
    sys.exit(main())
