#!/usr/bin/python3
"""Plots the spectral separation of `flume reflection RUN_DIR --spectral`.

  /usr/bin/python3 scripts/plot_reflection_spectrum.py RUN_DIR

Reads RUN_DIR/reflection_spectrum.csv and RUN_DIR/reflection.json; writes
RUN_DIR/reflection_spectrum.png: the incident and reflected densities (top) and R(f) (bottom) over
the bulk band's neighbourhood, singular bins shaded, the bulk figures in the title.
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    run = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(run, "reflection_spectrum.csv"))))
    f = np.array([float(r["f_hz"]) for r in rows])
    si = np.array([float(r["S_incident_m2_per_hz"]) for r in rows])
    sr = np.array([float(r["S_reflected_m2_per_hz"]) for r in rows])
    rr = np.array([float(r["R"]) for r in rows])
    sing = np.array([r["singular"] == "1" for r in rows])
    meta = json.load(open(os.path.join(run, "reflection.json")))
    lo, hi = meta["band_hz"]
    view = (f >= 0.5 * lo) & (f <= 1.2 * hi)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    a1.plot(f[view], si[view], label="incident")
    a1.plot(f[view], sr[view], label="reflected")
    a1.set_ylabel("S [m$^2$/Hz]")
    a1.legend()
    a2.plot(f[view], rr[view], "k.", ms=3)
    top = np.nanmax(rr[view]) if np.any(np.isfinite(rr[view])) else 1.0
    a2.set_ylim(0, max(1.1, 1.05 * top))
    a2.set_ylabel("R(f)")
    a2.set_xlabel("f [Hz]")
    for ax in (a1, a2):
        ax.axvspan(lo, hi, color="0.93", zorder=0)
        for x in f[view & sing]:
            ax.axvline(x, color="tab:red", alpha=0.15, lw=2)
    i, r = meta["incident"], meta["reflected"]
    a1.set_title(f"H_m0 incident {i['hm0_m']:.4f} m, reflected {r['hm0_m']:.4f} m, T_p {i['tp_s']:.2f} s, "
                 f"K_r {meta['bulk_reflection_coefficient']:.3f}\n(band shaded grey, singular bins red; "
                 f"{meta['segments']} Hann segments of {meta['segment_s']:.1f} s)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "reflection_spectrum.png"), dpi=110)


if __name__ == "__main__":
    main()
