#!/usr/bin/python3
"""The dam break on a wall against Buchner's (2002) experiment, at several resolutions.

usage: scripts/dam_break_wall_study.py [--flume build/flume] [--scene cases/dam_break/zhou_impact.yaml]
                                       [--set KEY.PATH=VALUE ...]
                                       [--runs runs/dam_break_wall] [--d0-mm 15 10 6 4] [--threads 2]
                                       [--analyse-only] [--png docs/img/dam_break_wall_pressure.png]
                                       [--json docs/dam_break_wall_results.json]

For each d0: runs `flume run SCENE [--set ...] --set d0_m=D0` into RUNS/d0_<mm>mm (skipped when
that run's manifest says it completed; a run that was stopped or interrupted continues from its checkpoint with --resume; a failed one, a
monitor trip say, runs again from the start). Then reads the probes p1 (z = 0.16 m) and p2
(z = 0.584 m) of every run, the means of the sensor faces p1_face_* (z = 0.151-0.160 m) and
p2_face_* (0.575-0.584 m), and the wall profile wall_z* (z = 0.02-0.40 m), and compares them with the
experiment (tests/data/dambreak_wall_pressure_buchner2002_P1.csv, _P2.csv), in t* = t sqrt(g/H) and
p* = p/(rho0 g H). The face is the sensor read as the TrixiParticles.jl validation of this case
reads it: 9 mm high with its top at the experiment's stated height (Greco's remark that the stated
position is best taken as the top of the transducer); at d0 >= 4 mm it differs little from the point.
Both readings of P1 are scored:
  impact    the first t* at which p1* exceeds 0.1 (the experiment: linear between its samples)
  peak      the largest smoothed p1* on t* < 3.2 (the first peak; the experiment's is 0.687)
  plateau   the mean p1* over 3.2 <= t* <= 5.2 (the experiment's mean of its samples there)
  max       the largest smoothed p1* over the whole run, against twice the experiment's largest
P2, wetted only by the run-up jet and its fall (the experiment: t* = 4.6-6.3), is scored by when its
smoothed p2* first reaches 0.1, its largest value and when (p2_metrics).
The same wall is also compared with an independent 2D computation of this case, De Courcy et al.
(2024, incompressible delta-SPH, tests/data/dambreak_wall_pressure_decourcy2024_P*.csv): the means of
the probe faces dc1_face_* ... dc4_face_* (their four sensor lines, dc4 at Buchner's P1 height) over
the plateau window and its two halves, against theirs (window_mean: means of 0.05-wide bins in t*).
The SPH series is smoothed by a centred moving average over 0.05 in t* (about 12 ms: a pressure
transducer's face averages over a few millimetres and a few milliseconds; the acoustic ringing of
weakly compressible SPH is faster). The targets of the wall-boundary work: impact within 0.15,
peak within 25 %, plateau within 10 %, max under twice the experiment's largest. Writes the JSON
and one PNG: p1* and p2* of every resolution over the experiment, and the plateau's mean pressure
along the wall against height with the experiment's P1 and P2 plateau means.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_series import default_flume, read_csv, resolved_scene, set_arguments  # noqa: E402

H_M = 0.6
G_M_S2 = 9.81
RHO0 = 1000.0
SMOOTH_T_STAR = 0.05
IMPACT_P_STAR = 0.1
PLATEAU = (3.2, 5.2)
PLOTTED = ("p1", "p1_face", "p2")   # the probes of the three series panels, in their order
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")


def experiment(name):
    d = read_csv(os.path.join(DATA, f"dambreak_wall_pressure_buchner2002_{name}.csv"))
    return list(d["t_star"]), list(d["p_star"])


# The four sensor lines of De Courcy et al. (2024)'s 2D computation (tests/data/README.md): probe
# faces dc1_face_* ... dc4_face_* of the scene, z range of each.
REFERENCE_2D = {"dc1": (0.0018, 0.0102), "dc2": (0.0258, 0.0342), "dc3": (0.0558, 0.0642), "dc4": (0.1558, 0.1642)}
BIN_T_STAR = 0.05


def reference_2d(name):
    """t* and p* of De Courcy et al.'s sensor dcN (their PN), as digitised (unevenly spaced)."""
    d = read_csv(os.path.join(DATA, f"dambreak_wall_pressure_decourcy2024_P{name[2:]}.csv"))
    return list(d["time"]), list(d[f"P{name[2:]}"])


def window_mean(t, p, lo, hi):
    """Mean of p over lo <= t <= hi as the mean of its 0.05-wide bins (the digitised samples are uneven;
    for evenly sampled series it is the plain mean up to the bins' edges)."""
    bins = []
    a = lo
    while a < hi - 1e-12:
        inside = [v for ti, v in zip(t, p) if a <= ti < a + BIN_T_STAR]
        if inside:
            bins.append(sum(inside) / len(inside))
        a += BIN_T_STAR
    return sum(bins) / len(bins) if bins else None


def moving_average(t, p, width):
    out, lo, hi, acc = [], 0, 0, 0.0
    for i, ti in enumerate(t):
        while hi < len(t) and t[hi] <= ti + 0.5 * width:
            acc += p[hi]
            hi += 1
        while t[lo] < ti - 0.5 * width:
            acc -= p[lo]
            lo += 1
        out.append(acc / (hi - lo))
    return out


def first_crossing(t, p, level):
    """The first t at which p reaches level (linear between samples; the first sample's t when the
    series, which starts when the probe is first wet, starts at or above it)."""
    if p and p[0] >= level:
        return t[0]
    for i in range(1, len(t)):
        if p[i - 1] < level <= p[i]:
            return t[i - 1] + (level - p[i - 1]) / (p[i] - p[i - 1]) * (t[i] - t[i - 1])
    return None


def metrics(t, p, smoothed):
    inside = [v for ti, v in zip(t, p) if PLATEAU[0] <= ti <= PLATEAU[1]]
    early = [v for ti, v in zip(t, smoothed) if ti < PLATEAU[0]]
    return {
        "impact_t_star": first_crossing(t, smoothed, IMPACT_P_STAR),
        "first_peak_p_star": max(early) if early else None,
        "plateau_p_star": sum(inside) / len(inside) if inside else None,
        "max_p_star": max(smoothed) if smoothed else None,
        "end_t_star": t[-1] if t else None,
    }


def p2_metrics(t, smoothed):
    """P2 (z = 0.584 m) is wetted only by the run-up jet and its fall (the experiment: from t* = 4.6
    to 6.3): when it first reaches p* = 0.1, and its largest value and when."""
    if not smoothed:
        return {"arrival_t_star": None, "peak_p_star": None, "peak_t_star": None}
    i = max(range(len(smoothed)), key=lambda k: smoothed[k])
    return {"arrival_t_star": first_crossing(t, smoothed, IMPACT_P_STAR), "peak_p_star": smoothed[i],
            "peak_t_star": t[i]}


def print_table(header, rows):
    """A markdown table (the docs' form)."""
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(str(c) for c in row) + " |")


def run_status(run_dir):
    try:
        with open(os.path.join(run_dir, "manifest.json")) as f:
            return json.load(f).get("status")
    except (OSError, ValueError):
        return None


def run(args, d0_mm):
    name = f"d0_{d0_mm:g}mm"
    run_dir = os.path.join(args.runs, name)
    if run_status(run_dir) == "completed":
        return run_dir
    os.makedirs(args.runs, exist_ok=True)
    resumable = run_status(run_dir) in ("stopped", "interrupted", "running") and os.path.exists(
        os.path.join(run_dir, "checkpoint.bin"))
    if resumable:
        cmd = [args.flume, "run", "--resume", run_dir]
    else:
        cmd = [args.flume, "run", args.scene, *set_arguments(args.set), "--set", f"d0_m={d0_mm / 1000.0!r}", "--out", run_dir,
               "--overwrite"]
    cmd += ["--threads", str(args.threads), "--quiet"]
    print(" ".join(cmd), flush=True)
    rc = subprocess.call(cmd)
    if rc != 0:
        print(f"{name}: flume run exited {rc}", flush=True)
    return run_dir


def probe_series(cols, probe):
    """t* and p* of a probe: the point probe PROBE, or with PROBE ending in '_face' the mean of the
    probes PROBE_0, PROBE_1, ... (a dry point counts as zero pressure)."""
    if probe.endswith("_face"):
        keys = sorted(k for k in cols if k.startswith(probe + "_") and k.endswith("_Pa"))
    else:
        keys = [k for k in cols if k == probe + "_Pa"]
    if not keys:
        return [], []
    scale_t, scale_p = math.sqrt(G_M_S2 / H_M), 1.0 / (RHO0 * G_M_S2 * H_M)
    t_out, p_out = [], []
    for i, t in enumerate(cols["t_s"]):
        values = [cols[k][i] for k in keys]
        if not any(math.isfinite(v) for v in values):
            continue
        t_out.append(t * scale_t)
        p_out.append(scale_p * sum(v if math.isfinite(v) else 0.0 for v in values) / len(values))
    return t_out, p_out


def plateau_profile(cols, probe_heights):
    """(z, plateau mean p*) along the far wall: the probes p1, p2 and wall_z* at their heights
    (probe_heights: name -> z_m from the run's scene), averaged over the plateau window's samples in
    which the probe is wet (probe_series drops dry rows)."""
    out = []
    for name, z in probe_heights.items():
        if not (name.startswith("wall_z") or name in ("p1", "p2")):
            continue
        t, p = probe_series(cols, name)
        inside = [v for ti, v in zip(t, p) if PLATEAU[0] <= ti <= PLATEAU[1]]
        if inside:
            out.append((z, sum(inside) / len(inside)))
    return sorted(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flume", default=default_flume())
    ap.add_argument("--scene", default=os.path.join(HERE, "..", "cases", "dam_break", "zhou_impact.yaml"))
    ap.add_argument("--runs", default="runs/dam_break_wall")
    ap.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                    help="passed to flume run --set (repeatable), e.g. 'physics.walls={name: mdbc_walls}'")
    ap.add_argument("--d0-mm", type=float, nargs="+", default=[15, 10, 6, 4])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--analyse-only", action="store_true")
    ap.add_argument("--png", default=os.path.join(HERE, "..", "docs", "img", "dam_break_wall_pressure.png"))
    ap.add_argument("--json", default=os.path.join(HERE, "..", "docs", "dam_break_wall_results.json"))
    args = ap.parse_args()

    t1, p1 = experiment("P1")
    t2, p2 = experiment("P2")
    ref = metrics(t1, p1, p1)
    ref["max_p_star"] = max(p1)
    ref2 = p2_metrics(t2, p2)
    half = 0.5 * (PLATEAU[0] + PLATEAU[1])
    ref2d = {}
    for name in REFERENCE_2D:
        tr, pr = reference_2d(name)
        early = [v for ti, v in zip(tr, pr) if ti < PLATEAU[0]]
        ref2d[name] = {"z_m": list(REFERENCE_2D[name]), "impact_t_star": first_crossing(tr, pr, IMPACT_P_STAR),
                       "first_peak_p_star": max(early) if early else None,
                       "plateau_p_star": window_mean(tr, pr, *PLATEAU),
                       "first_half_p_star": window_mean(tr, pr, PLATEAU[0], half),
                       "second_half_p_star": window_mean(tr, pr, half, PLATEAU[1])}
    results = {"experiment_P1": ref, "experiment_P2": ref2, "reference_2d": ref2d, "readings": {}, "readings_P2": {},
               "readings_2d": {}}
    fig, axes = plt.subplots(2, 3, figsize=(18, 8))
    series_axes = (axes[0][0], axes[0][1], axes[1][0])
    ref_axes = {"dc4": axes[0][2], "dc1": axes[1][2]}
    for name, ax in ref_axes.items():
        tr, pr = reference_2d(name)
        ax.plot(tr, pr, "ks", ms=2, label="De Courcy et al. (2024), 2D")
    for ax, (tr, pr) in zip(series_axes, ((t1, p1), (t1, p1), (t2, p2))):
        ax.plot(tr, pr, "ko", ms=3, label="Buchner (2002)")
    exp_p2_plateau = [v for ti, v in zip(t2, p2) if PLATEAU[0] <= ti <= PLATEAU[1]]
    axes[1][1].plot([ref["plateau_p_star"], sum(exp_p2_plateau) / len(exp_p2_plateau)], [0.16, 0.584], "ko",
                    ms=6, label="Buchner (2002), P1 and P2")
    axes[1][1].plot([r["plateau_p_star"] for r in ref2d.values()], [sum(r["z_m"]) / 2 for r in ref2d.values()], "ks",
                    ms=6, mfc="none", label="De Courcy et al. (2024), 2D")
    for d0_mm in args.d0_mm:
        run_dir = os.path.join(args.runs, f"d0_{d0_mm:g}mm") if args.analyse_only else run(args, d0_mm)
        if not os.path.exists(os.path.join(run_dir, "probes.csv")):
            print(f"d0 = {d0_mm:g} mm: no probes.csv in {run_dir}")
            continue
        cols = read_csv(os.path.join(run_dir, "probes.csv"))
        label = f"d0 = {d0_mm:g} mm (H/d0 = {H_M / (d0_mm / 1000):.0f})"
        for probe in ("p1", "p1_face", "p2", "p2_face"):
            t, p = probe_series(cols, probe)
            if not t:
                continue
            s = moving_average(t, p, SMOOTH_T_STAR)
            if probe in PLOTTED:
                series_axes[PLOTTED.index(probe)].plot(t, s, lw=1, label=label)
            if probe.startswith("p2"):
                m = p2_metrics(t, s)
                m["arrival_error"] = (None if m["arrival_t_star"] is None
                                      else m["arrival_t_star"] - ref2["arrival_t_star"])
                m["peak_error"] = m["peak_p_star"] / ref2["peak_p_star"] - 1.0
                m["peak_time_error"] = m["peak_t_star"] - ref2["peak_t_star"]
                results["readings_P2"].setdefault(probe, {})[f"{d0_mm:g}"] = m
                continue
            m = metrics(t, p, s)
            m["status"] = run_status(run_dir)
            m["impact_error"] = None if m["impact_t_star"] is None else m["impact_t_star"] - ref["impact_t_star"]
            m["first_peak_error"] = m["first_peak_p_star"] / ref["first_peak_p_star"] - 1.0
            m["plateau_error"] = None if m["plateau_p_star"] is None else m["plateau_p_star"] / ref["plateau_p_star"] - 1.0
            m["max_over_twice_experiment"] = m["max_p_star"] / (2.0 * ref["max_p_star"])
            results["readings"].setdefault(probe, {})[f"{d0_mm:g}"] = m
        for name, r in ref2d.items():
            t, p = probe_series(cols, name + "_face")
            if not t:
                continue
            smoothed = moving_average(t, p, SMOOTH_T_STAR)
            if name in ref_axes:
                ref_axes[name].plot(t, smoothed, lw=1, label=label)
            early = [v for ti, v in zip(t, smoothed) if ti < PLATEAU[0]]
            m = {"impact_t_star": first_crossing(t, smoothed, IMPACT_P_STAR),
                 "first_peak_p_star": max(early) if early else None,
                 "plateau_p_star": window_mean(t, p, *PLATEAU), "first_half_p_star": window_mean(t, p, PLATEAU[0], half),
                 "second_half_p_star": window_mean(t, p, half, PLATEAU[1])}
            m["plateau_error"] = None if m["plateau_p_star"] is None else m["plateau_p_star"] / r["plateau_p_star"] - 1.0
            results["readings_2d"].setdefault(name, {})[f"{d0_mm:g}"] = m
        scene = resolved_scene(os.path.join(run_dir, "scene.yaml"), args.flume)
        heights = {pr["name"]: pr["z_m"] for pr in scene["probes"] if pr["kind"] == "point_pressure"}
        profile = plateau_profile(cols, heights)
        if profile:
            axes[1][1].plot([p for _, p in profile], [z for z, _ in profile], "-o", ms=3, lw=1, label=label)
            results.setdefault("plateau_profile", {})[f"{d0_mm:g}"] = [{"z_m": z, "p_star": p} for z, p in profile]
    titles = ("P1: point on the wall at z = 0.16 m", "P1: sensor face 0.151-0.160 m, averaged",
              "P2: point at z = 0.584 m")   # PLOTTED
    for ax, title in zip(series_axes, titles):
        ax.set_ylabel("p / (rho g H)")
        ax.set_xlabel("t sqrt(g/H)")
        ax.set_xlim(0, 8)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for name, ax in ref_axes.items():
        lo, hi = REFERENCE_2D[name]
        ax.set_title(f"far wall, sensor line z = {lo}-{hi} m, against the 2D reference", fontsize=10)
        ax.set_ylabel("p / (rho g H)")
        ax.set_xlabel("t sqrt(g/H)")
        ax.set_xlim(0, 8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for ax in (*axes[0], axes[1][2]):
        ax.axvspan(*PLATEAU, color="0.9", zorder=0)
    ax = axes[1][1]
    ax.set_title(f"far wall, mean over {PLATEAU[0]} <= t sqrt(g/H) <= {PLATEAU[1]}", fontsize=10)
    ax.set_xlabel("p / (rho g H)")
    ax.set_ylabel("z [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.png)), exist_ok=True)
    fig.savefig(args.png, dpi=110)
    with open(args.json + ".tmp", "w") as f:
        json.dump(results, f, indent=1)
    os.replace(args.json + ".tmp", args.json)
    print(f"experiment P1: impact {ref['impact_t_star']:.3f}, first peak {ref['first_peak_p_star']:.3f}, "
          f"plateau {ref['plateau_p_star']:.3f}, largest {ref['max_p_star']:.3f}")
    p1_rows = []
    for reading, runs in results["readings"].items():
        for d0, m in runs.items():
            imp = "none" if m["impact_t_star"] is None else f"{m['impact_t_star']:.3f} ({m['impact_error']:+.3f})"
            pla = "-" if m["plateau_p_star"] is None else f"{m['plateau_p_star']:.3f} ({100 * m['plateau_error']:+.1f} %)"
            p1_rows.append(["point z = 0.16 m" if reading == "p1" else "face 0.151-0.160 m", d0, m["status"],
                            f"{m['end_t_star']:.2f}", imp,
                            f"{m['first_peak_p_star']:.3f} ({100 * m['first_peak_error']:+.1f} %)", pla,
                            f"{m['max_over_twice_experiment']:.2f}"])
    print_table(["P1 reading", "d0 [mm]", "status", "end t*", "impact t* (error)", "first peak (error)",
                 "plateau (error)", "max / (2 x exp. max)"], p1_rows)
    print(f"experiment P2: p* = 0.1 at t* {ref2['arrival_t_star']:.3f}, largest {ref2['peak_p_star']:.3f} "
          f"at t* {ref2['peak_t_star']:.3f}")
    p2_rows = []
    for reading, runs in results["readings_P2"].items():
        for d0, m in runs.items():
            arr = "never" if m["arrival_t_star"] is None else f"{m['arrival_t_star']:.3f} ({m['arrival_error']:+.3f})"
            p2_rows.append(["point z = 0.584 m" if reading == "p2" else "face 0.575-0.584 m", d0, arr,
                            f"{m['peak_p_star']:.3f} ({100 * m['peak_error']:+.1f} %)",
                            f"{m['peak_t_star']:.2f} ({m['peak_time_error']:+.2f})"])
    print_table(["P2 reading", "d0 [mm]", "p* = 0.1 at t* (error)", "largest (error)", "at t* (error)"], p2_rows)
    rows_2d = []
    for name, r in ref2d.items():
        lo, hi = REFERENCE_2D[name]
        rows_2d.append([f"{lo}-{hi}", "De Courcy (2D)", f"{r['impact_t_star']:.2f}", f"{r['first_peak_p_star']:.3f}",
                        f"{r['plateau_p_star']:.3f}", f"{r['first_half_p_star']:.3f} / {r['second_half_p_star']:.3f}"])
        for d0, m in results["readings_2d"].get(name, {}).items():
            if m["plateau_p_star"] is None:
                continue
            imp = "none" if m["impact_t_star"] is None else f"{m['impact_t_star']:.2f}"
            # A run that stopped inside the window has no second half (and a plateau of what it reached).
            half_means = " / ".join("-" if v is None else f"{v:.3f}"
                                    for v in (m["first_half_p_star"], m["second_half_p_star"]))
            rows_2d.append([f"{lo}-{hi}", d0, imp, f"{m['first_peak_p_star']:.3f}",
                            f"{m['plateau_p_star']:.3f} ({100 * m['plateau_error']:+.1f} %)", half_means])
    print_table(["sensor line z [m]", "d0 [mm]", "p* = 0.1 at t*", f"largest before {PLATEAU[0]}",
                 f"mean {PLATEAU[0]}-{PLATEAU[1]} (error)",
                 f"mean {PLATEAU[0]}-{half:g} / {half:g}-{PLATEAU[1]}"], rows_2d)

if __name__ == "__main__":
    main()
