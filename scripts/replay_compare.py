#!/usr/bin/python3
"""The paddle's one-period mean in several `flume run` or `flume replay` folders, on one plot.

For controller designs replayed against one gauge record (`flume replay RUN --controller-scene S
--out DIR`): prints each folder's largest |mean| from --from-s on (in mm and as a fraction of the
nominal stroke S of the target wave) and draws the means against the +-5 % of S band.

Usage:
  /usr/bin/python3 scripts/replay_compare.py DIR[=LABEL] ... [--period-s 1.3] [--target-height-m 0.10]
      [--depth-m 0.325] [--from-s 23] --png docs/img/replay_drift_corner.png
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from semi_infinite_analyse import paddle_mean, piston_stroke_m  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folders", nargs="+", help="DIR or DIR=LABEL")
    p.add_argument("--period-s", type=float, default=1.3)
    p.add_argument("--target-height-m", type=float, default=0.10)
    p.add_argument("--depth-m", type=float, default=0.325)
    p.add_argument("--from-s", type=float, default=10.0)
    p.add_argument("--title", default="Paddle mean over one period")
    p.add_argument("--png", required=True)
    p.add_argument("--flume", default=None, help="the flume command (default: build/flume of this repository)")
    a = p.parse_args()

    stroke = piston_stroke_m(a.flume, a.target_height_m, a.period_s, a.depth_m)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for spec in a.folders:
        folder, _, label = (spec, "", "") if os.path.isdir(spec) else spec.partition("=")
        (t, mean), _ = paddle_mean(folder, a.period_s)
        after = t >= a.from_s
        if not after.any():
            print(f"{label or folder}: the record ends at {t[-1]:.1f} s, before --from-s {a.from_s:g} s")
            ax.plot(t, mean * 1e3, lw=1.2, label=f"{label or folder}: ends before {a.from_s:g} s")
            continue
        i = np.argmax(np.abs(mean[after]))
        worst = abs(mean[after][i])
        print(f"{label or folder}: largest |mean| from {a.from_s:g} s = {worst * 1e3:.2f} mm at "
              f"{t[after][i]:.1f} s = {worst / stroke * 100:.1f} % of S")
        ax.plot(t, mean * 1e3, lw=1.2, label=f"{label or folder}: {worst / stroke * 100:.1f} % of S")
    ax.axhspan(-0.05 * stroke * 1e3, 0.05 * stroke * 1e3, color="g", alpha=0.15, label="+-5 % of S")
    ax.axvline(a.from_s, color="k", ls=":", lw=1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("paddle mean over one period [mm]")
    ax.set_title(a.title)
    ax.legend(fontsize=8)
    os.makedirs(os.path.dirname(a.png) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print(f"wrote {a.png}")


if __name__ == "__main__":
    sys.exit(main())
