#!/usr/bin/python3
"""Hybrid inlet study (cases/hybrid_inlet/README.md): does the hybrid's SPH inlet launch the wave as an SPH
paddle does?

Runs the scenes of cases/hybrid_inlet/ with `flume run` (resumable: a run whose manifest says completed
or failed is not rerun, an interrupted one is resumed) and compares, at the same distance from the
generator, the first harmonic of the SPH wave made by the real paddle (whole.yaml, whole_second_order.yaml)
with the one the hybrid's inlet makes behind the linear far field (hybrid.yaml, hybrid_two_signal.yaml).
Per run:
- the generated amplitude a_B: the paddle's first harmonic after the ramp times Biesel's H/S (as
  scripts/wave_decay_study.py); for a hybrid also a_I, the far field's incident wave at the interface
  (diagnostics `interface_eta_incident_m`), over the same kind of window;
- per SPH gauge at distance s from its generator (the paddle, or the inlet of a hybrid): a window of
  incident wave only, from the end of the ramp's passage (t_ramp + x/c_g + T/4, x from the real paddle)
  to the return of the far wall's reflection or the end of the run, whole periods; in it the first and
  second harmonics a1, a2 (least squares with the mean); a1 is scored against a_I (hybrid) or a_B;
- the local wavenumber of the first harmonic between neighbouring gauges, from the phases of a1 in the
  window of the farthest gauge (one time base for all gauges), against linear theory's k.
The hybrid's a1/a_I at each s is compared with the whole flume's a1/a_B at the same s.

Usage:
  /usr/bin/python3 scripts/hybrid_inlet_study.py [--flume build/flume] [--runs-dir runs/hybrid_inlet]
      [--scenes whole,hybrid,...] [--no-run] [--threads 2]
      [--png docs/img/hybrid_inlet_near_field.png] [--json docs/hybrid_inlet_results.json]
  /usr/bin/python3 scripts/hybrid_inlet_study.py --self-check [--flume build/flume]
Prints a markdown table of the results. --self-check analyses synthetic records of the whole and the
hybrid scene (a wave of known amplitude profile, wavenumber and second harmonic) and exits non-zero
unless the analysis gives them back.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import linear_theory, read_csv, resolved_scene  # noqa: E402
from wave_decay_study import (DEPTH_M, HEIGHT_M, PERIOD_S, generated_amplitude_m,  # noqa: E402
                              harmonic_coefficients, harmonic_fit, incident_window, run_variant)

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE_DIR = os.path.join(REPO, "cases", "hybrid_inlet")
SCENES = [
    ("whole", "SPH from the paddle (first-order generation)"),
    ("hybrid", "hybrid, filter inlet at 2.3 m"),
    ("hybrid_two_signal", "hybrid, two-signal inlet at 2.3 m"),
    ("whole_second_order", "SPH from the paddle, Madsen's second-order generation"),
]


def analyse(name, label, run_dir, scene_path, flume, periods_by_distance=None):
    s = resolved_scene(scene_path, flume)
    theory = linear_theory(PERIOD_S, DEPTH_M, HEIGHT_M, flume)
    cg, k_lin = theory["group_velocity_m_per_s"], theory["k_per_m"]
    omega = 2 * math.pi / PERIOD_S
    length = s["geometry"]["walls"][0]["points_m"][1][0]
    xi = s["hybrid"]["interface_x_m"] if s.get("fluid") == "hybrid" else None
    manifest = json.load(open(os.path.join(run_dir, "manifest.json")))
    probes = read_csv(os.path.join(run_dir, "probes.csv"))
    exchange = read_csv(os.path.join(run_dir, "exchange.csv"))
    t = probes["t_s"]

    a_b = generated_amplitude_m(exchange, theory, omega)
    reference, a_i = a_b, None
    if xi is not None:
        d = read_csv(os.path.join(run_dir, "diagnostics.csv"))
        n, a, b = incident_window(float(d["t_s"][-1]), xi, length, cg)
        sel = (d["t_s"] >= a) & (d["t_s"] <= b)
        a_i = harmonic_fit(d["t_s"][sel], d["interface_eta_incident_m"][sel], omega)[0]
        reference = a_i

    gauges = []
    for p in s["probes"]:
        if p["kind"] != "surface_elevation" or (xi is not None and p["x_m"] < xi):
            continue
        x = p["x_m"]
        n, w0, w1 = incident_window(float(t[-1]), x, length, cg)
        cap = (periods_by_distance or {}).get(round(x - (xi or 0.0), 3))
        if cap is not None and n > cap:   # the same age of wave as the whole flume's window there
            n, w1 = cap, w0 + cap * PERIOD_S
        if n < 1:
            continue
        sel = (t >= w0) & (t <= w1) & np.isfinite(probes[p["name"] + "_m"])
        a1, a2, _ = harmonic_fit(t[sel], probes[p["name"] + "_m"][sel], omega)
        gauges.append({"name": p["name"], "x_m": x, "distance_m": round(x - (xi or 0.0), 6), "periods": n,
                       "a1_m": a1, "a1_over_reference": a1 / reference, "a2_over_a1": a2 / a1})
    # Phases of all gauges over the farthest gauge's window: the local wavenumber between neighbours.
    far = max(gauges, key=lambda g: g["x_m"])
    n, w0, w1 = incident_window(float(t[-1]), far["x_m"], length, cg)
    sel = (t >= w0) & (t <= w1)
    # y = ... + a cos wt + b sin wt: the phase of a + i b grows as k x for a right-going wave
    phases = np.unwrap([math.atan2(c[2], c[1]) for c in
                        (harmonic_coefficients(t[sel], probes[g["name"] + "_m"][sel], omega) for g in gauges)])
    for g0, g1, p0, p1 in zip(gauges, gauges[1:], phases, phases[1:]):
        g1["local_k_per_m"] = (p1 - p0) / (g1["x_m"] - g0["x_m"])
    mean_k = float(np.polyfit([g["x_m"] for g in gauges], phases, 1)[0])
    return {"name": name, "label": label, "status": manifest.get("status"), "particles": manifest.get("particles"),
            "steps": manifest.get("steps"), "wall_s": manifest.get("wall_s"), "threads": manifest.get("threads"),
            "interface_x_m": xi, "generated_amplitude_m": a_b, "interface_incident_amplitude_m": a_i,
            "reference_amplitude_m": reference, "linear_k_per_m": k_lin, "mean_k_per_m": mean_k,
            "phase_window_s": [round(w0, 3), round(w1, 3)], "gauges": gauges}


def compare(results):
    """The hybrids' a1 against the whole flume's at the same distance from the generator."""
    whole = next((r for r in results if r["name"] == "whole"), None)
    if whole is None:
        return {}
    at = {round(g["distance_m"], 3): g["a1_over_reference"] for g in whole["gauges"]}
    out = {}
    for r in results:
        if r["interface_x_m"] is None:
            continue
        diffs = {d: g["a1_over_reference"] - at[d] for g in r["gauges"] if (d := round(g["distance_m"], 3)) in at}
        out[r["name"]] = {"a1_minus_whole_by_distance": diffs,
                          "largest_abs_difference": max(abs(v) for v in diffs.values()) if diffs else None}
    return out


def markdown_table(results):
    dists = sorted({round(g["distance_m"], 3) for r in results for g in r["gauges"]})
    head = "| run | a_I/a_B | " + " | ".join(f"{d:g} m" for d in dists) + " |"
    lines = [head, "|" + "---|" * (len(dists) + 2)]
    for r in results:
        by = {round(g["distance_m"], 3): g for g in r["gauges"]}
        ai = "-" if r["interface_incident_amplitude_m"] is None else \
            f"{r['interface_incident_amplitude_m'] / r['generated_amplitude_m']:.4f}"
        lines.append(f"| {r['name']} a1/a_ref | {ai} | " +
                     " | ".join(f"{by[d]['a1_over_reference']:.3f}" if d in by else "" for d in dists) + " |")
    for r in results:
        by = {round(g["distance_m"], 3): g for g in r["gauges"]}
        lines.append(f"| {r['name']} a2/a1 | | " +
                     " | ".join(f"{by[d]['a2_over_a1']:.3f}" if d in by else "" for d in dists) + " |")
    return "\n".join(lines)


def plot(results, png):
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2))
    styles = {"whole": "ko-", "hybrid": "rs--", "hybrid_two_signal": "b^--", "whole_second_order": "gv:"}
    for r in results:
        st = styles.get(r["name"], "o-")
        s = [g["distance_m"] for g in r["gauges"]]
        axes[0].plot(s, [g["a1_over_reference"] for g in r["gauges"]], st, label=r["label"])
        axes[1].plot(s, [g["a2_over_a1"] for g in r["gauges"]], st, label=r["label"])
        pairs = list(zip(r["gauges"], r["gauges"][1:]))   # local_k_per_m is on the second of each pair
        axes[2].plot([g["distance_m"] - 0.5 * (g["x_m"] - p["x_m"]) for p, g in pairs],
                     [g["local_k_per_m"] for _, g in pairs], st, label=r["label"])
    k_lin = results[0]["linear_k_per_m"]
    axes[0].axhspan(0.97, 1.03, color="0.9", zorder=0)
    axes[0].set_ylabel("a1 / a_B (whole) or a1 / a_I (hybrid); grey +-3 %")
    axes[1].set_ylabel("a2 / a1")
    axes[2].axhline(k_lin, color="0.5", lw=1)
    axes[2].set_ylabel(f"local wavenumber of a1 [1/m] (line: linear {k_lin:.3f})")
    for ax in axes:
        ax.set_xlabel("distance from the generator (paddle or inlet) [m]")
        ax.grid(True, alpha=0.3)
    axes[0].set_title("first harmonic, T = 1.3 s, H = 0.10 m, H/d0 = 10")
    axes[1].set_title("second harmonic over first")
    axes[2].set_title("phase slope between neighbouring gauges")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(png)), exist_ok=True)
    fig.savefig(png, dpi=100)


def write_synthetic_run(run_dir, scene_path, flume, a1_of_s, k_m, a2_m, a_b_m, a_i_m):
    """A run folder whose records hold the wave eta = a1(s) cos(k s' - w t) + a2 cos(2 (k s' - w t)) at
    every SPH gauge (s' = x - x_i, the distance behind the generator), a paddle motion whose Biesel wave
    is a_b_m and, for a hybrid, an incident wave at the interface of a_i_m."""
    s = resolved_scene(scene_path, flume)
    theory = linear_theory(PERIOD_S, DEPTH_M, HEIGHT_M, flume)
    omega = 2 * math.pi / PERIOD_S
    xi = s["hybrid"]["interface_x_m"] if s.get("fluid") == "hybrid" else 0.0
    t = np.arange(0.0, s["end_time_s"] + 1e-9, 0.01)
    os.makedirs(run_dir, exist_ok=True)
    cols = {"t_s": t}
    for p in s["probes"]:
        if p["kind"] == "surface_elevation":
            d = p["x_m"] - xi
            theta = k_m * d - omega * t
            cols[p["name"] + "_m"] = a1_of_s(d) * np.cos(theta) + a2_m * np.cos(2 * theta)
    def write(name, columns):
        names = list(columns)
        with open(os.path.join(run_dir, name), "w") as f:
            f.write(",".join(names) + "\n")
            for row in zip(*(columns[n] for n in names)):
                f.write(",".join(repr(float(v)) for v in row) + "\n")
    write("probes.csv", cols)
    write("exchange.csv", {"t_s": t, "controller.paddle_x_m": a_b_m / theory["c0_piston_H_over_S"] * np.sin(omega * t)})
    write("diagnostics.csv", {"t_s": t, "interface_eta_incident_m": a_i_m * np.cos(omega * t)})
    with open(os.path.join(run_dir, "manifest.json"), "w") as f:
        json.dump({"status": "completed"}, f)


def self_check(flume):
    """The analysis on synthetic records: amplitudes to 1e-3, the local wavenumber to 1e-3 1/m."""
    failures = []
    profile = lambda d: 0.05 * (1.0 + 0.03 * math.sin(3.3 * d))   # a slow modulation along the flume
    with tempfile.TemporaryDirectory() as tmp:
        for name, a_i in (("whole", None), ("hybrid", 0.049)):
            run_dir = os.path.join(tmp, name)
            scene = os.path.join(SCENE_DIR, name + ".yaml")
            write_synthetic_run(run_dir, scene, flume, profile, 3.2, 0.01, 0.05, a_i or 0.0)
            r = analyse(name, name, run_dir, scene, flume)
            reference = a_i or 0.05
            if abs(r["reference_amplitude_m"] - reference) > 1e-6:
                failures.append(f"{name}: reference amplitude {r['reference_amplitude_m']} against {reference}")
            for g in r["gauges"]:
                # over a window of whole periods the fit of the modulated wave is exact at the gauge
                if abs(g["a1_over_reference"] - profile(g["distance_m"]) / reference) > 1e-3:
                    failures.append(f"{name} {g['name']}: a1/ref {g['a1_over_reference']:.5f} against "
                                    f"{profile(g['distance_m']) / reference:.5f}")
                if abs(g["a2_over_a1"] - 0.01 / profile(g["distance_m"])) > 1e-3:
                    failures.append(f"{name} {g['name']}: a2/a1 {g['a2_over_a1']:.5f}")
                if "local_k_per_m" in g and abs(g["local_k_per_m"] - 3.2) > 1e-3:
                    failures.append(f"{name} {g['name']}: local k {g['local_k_per_m']:.5f} against 3.2")
            if len(r["gauges"]) < 11:
                failures.append(f"{name}: {len(r['gauges'])} gauges analysed, 11 expected")
    for f in failures:
        print("FAIL", f)
    print("hybrid_inlet_study self-check:", "failed" if failures else "passed")
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flume", default=os.path.join(REPO, "build", "flume"))
    ap.add_argument("--runs-dir", default=os.path.join("runs", "hybrid_inlet"))
    ap.add_argument("--scenes", default=",".join(n for n, _ in SCENES))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-run", action="store_true", help="only analyse the runs that exist")
    ap.add_argument("--png", default=os.path.join(REPO, "docs", "img", "hybrid_inlet_near_field.png"))
    ap.add_argument("--json", default=os.path.join(REPO, "docs", "hybrid_inlet_results.json"))
    ap.add_argument("--self-check", action="store_true", help="check the analysis on synthetic records")
    args = ap.parse_args()
    if args.self_check:
        raise SystemExit(self_check(args.flume))
    labels = dict(SCENES)
    names = [n for n in args.scenes.split(",") if n]
    unknown = [n for n in names if n not in labels]
    if unknown:
        raise SystemExit(f"--scenes: unknown {unknown}; expected some of {list(labels)}")
    os.makedirs(args.runs_dir, exist_ok=True)
    results, periods = [], None
    # The whole flume first: every other run's window at a distance is cut to the periods the whole
    # flume's has there (its wall's reflection closes it sooner), so all compare the same age of wave.
    for name in sorted(names, key=lambda n: n != "whole"):
        if not args.no_run:
            run_variant(args.flume, name, args.runs_dir, args.threads, None, SCENE_DIR)
        run_dir = os.path.join(args.runs_dir, name)
        if os.path.exists(os.path.join(run_dir, "probes.csv")):
            results.append(analyse(name, labels[name], run_dir, os.path.join(SCENE_DIR, name + ".yaml"), args.flume,
                                   periods))
            if name == "whole":
                periods = {round(g["distance_m"], 3): g["periods"] for g in results[-1]["gauges"]}
    if not results:
        raise SystemExit(f"no runs with probes.csv under {args.runs_dir}")
    report = {"runs": results, "hybrid_against_whole": compare(results)}
    tmp = args.json + ".tmp"
    with open(tmp, "w") as f:
        json.dump(report, f, indent=1)
    os.replace(tmp, args.json)
    plot(results, args.png)
    print(markdown_table(results))
    for name, c in report["hybrid_against_whole"].items():
        print(f"{name}: largest |a1/a_I - whole a1/a_B| at the same distance {c['largest_abs_difference']:.4f}")


if __name__ == "__main__":
    main()
