#!/usr/bin/python3
"""A hybrid run of the LNEC breakwater against the whole flume's with the same physics.

Usage:
  /usr/bin/python3 scripts/lnec_hybrid_compare.py WHOLE_RUN HYBRID_RUN [--from-s 3] [--to-s 6]
      [--gauges G1 G2 G3 G4]

Both folders must have been analysed by scripts/lnec_analyse.py (it writes overtopping_per_wave.csv).
Prints and writes HYBRID_RUN/hybrid_vs_whole.json: the cumulative overtopping after each wave of both
runs and the hybrid's relative difference, and at each gauge the mean zero-up-crossing wave height
over [--from-s, --to-s] (default 3-6 s: the incident waves, before the structure's reflection) of
both runs and its relative difference.
"""
import argparse
import csv
import json
import os

import numpy as np


def overtopping(run):
    with open(os.path.join(run, "overtopping_per_wave.csv")) as f:
        return {r["wave"]: float(r["simulated_cumulative_m3_per_m"]) for r in csv.DictReader(f)}


def mean_height(run, gauge, t0, t1):
    """Mean zero-up-crossing height of the gauge's record over [t0, t1] (samples without a reading skipped)."""
    d = np.genfromtxt(os.path.join(run, "probes.csv"), delimiter=",", names=True)
    t, eta = d["t_s"], d[f"{gauge}_m"]
    keep = (t >= t0) & (t <= t1) & np.isfinite(eta)
    eta = eta[keep] - eta[keep].mean()
    up = np.where((eta[:-1] < 0) & (eta[1:] >= 0))[0]
    heights = [eta[a:b].max() - eta[a:b].min() for a, b in zip(up[:-1], up[1:])]
    return float(np.mean(heights)) if heights else float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("whole")
    p.add_argument("hybrid")
    p.add_argument("--from-s", type=float, default=3.0)
    p.add_argument("--to-s", type=float, default=6.0)
    p.add_argument("--gauges", nargs="+", default=["G1", "G2", "G3", "G4"])
    a = p.parse_args()
    whole, hybrid = overtopping(a.whole), overtopping(a.hybrid)
    result = {"window_s": [a.from_s, a.to_s], "overtopping": {}, "heights": {}}
    for wave in whole:
        if wave in hybrid:
            result["overtopping"][wave] = {"whole": whole[wave], "hybrid": hybrid[wave],
                                           "difference": hybrid[wave] / whole[wave] - 1.0 if whole[wave] else float("nan")}
    for g in a.gauges:
        hw, hh = mean_height(a.whole, g, a.from_s, a.to_s), mean_height(a.hybrid, g, a.from_s, a.to_s)
        result["heights"][g] = {"whole_m": hw, "hybrid_m": hh, "difference": hh / hw - 1.0 if hw else float("nan")}
    for wave, v in result["overtopping"].items():
        print(f"{wave}: whole {v['whole']:.5f} hybrid {v['hybrid']:.5f} m3/m ({100 * v['difference']:+.1f} %)")
    for g, v in result["heights"].items():
        print(f"{g}: whole {v['whole_m']:.4f} hybrid {v['hybrid_m']:.4f} m ({100 * v['difference']:+.1f} %) "
              f"over {a.from_s:g}-{a.to_s:g} s")
    with open(os.path.join(a.hybrid, "hybrid_vs_whole.json"), "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
