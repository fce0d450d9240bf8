#!/usr/bin/python3
"""Plot the output of `flume controller`: |R| vs kh (analytic continuous, with the coupling hold,
and measured in the modal flume), and the gain's magnitude and phase against the ideal gain.
Usage: /usr/bin/python3 scripts/plot_controller.py DIR [TITLE]  -> DIR/controller.png"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    # An empty cell (diverged_at_s of a packet that did not diverge) reads as NaN.
    return {k: [float(r[k]) if r[k] != "" else math.nan for r in rows] for k in (rows[0].keys() if rows else [])}


def main():
    out = sys.argv[1]
    title = sys.argv[2] if len(sys.argv) > 2 else ""
    a = read(os.path.join(out, "controller_analytic.csv"))
    m = read(os.path.join(out, "controller_measured.csv"))
    fig, ax = plt.subplots(3, 1, figsize=(7, 9), sharex=True)
    ax[0].plot(a["kh"], [100 * v for v in a["R_continuous"]], label="formula, continuous loop")
    ax[0].plot(a["kh"], [100 * v for v in a["R_with_hold"]], "--", label="formula with coupling hold")
    if m:
        stable = [(k, r) for k, r in zip(m["kh"], m["R_measured"]) if math.isfinite(r)]
        ax[0].plot([k for k, _ in stable], [100 * r for _, r in stable], "o", label="measured, modal flume packet")
        for i, k in enumerate(k for k, r in zip(m["kh"], m["R_measured"]) if not math.isfinite(r)):
            ax[0].axvline(k, color="r", ls=":", label="packet diverged (loop unstable at this step)" if i == 0 else None)
    ax[0].set_ylabel("|R| [%]")
    ax[0].legend()
    ax[0].grid(True, alpha=0.3)
    ax[1].plot(a["kh"], a["gain_magnitude_over_K"], label="|G| / sqrt(g/h)")
    ax[1].plot(a["kh"], a["ideal_magnitude_over_K"], ":", label="ideal |G_id| / sqrt(g/h)")
    ax[1].set_ylabel("gain magnitude")
    ax[1].legend()
    ax[1].grid(True, alpha=0.3)
    ax[2].plot(a["kh"], a["gain_phase_deg"], label="arg G")
    ax[2].plot(a["kh"], a["ideal_phase_deg"], ":", label="ideal arg G_id")
    ax[2].set_ylabel("phase [deg]")
    ax[2].set_xlabel("kh")
    ax[2].legend()
    ax[2].grid(True, alpha=0.3)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "controller.png"), dpi=110)


if __name__ == "__main__":
    main()
