#!/usr/bin/python3
"""Analyses a `flume run` of the LNEC breakwater case (cases/lnec_breakwater) against the seed study.

Usage: /usr/bin/python3 scripts/lnec_analyse.py RUN_DIR [--no-plots]

Reads RUN_DIR/probes.csv, RUN_DIR/manifest.json and RUN_DIR/snapshots/particles_*.h5 and writes into
RUN_DIR:
  overtopping_per_wave.csv   cumulative overtopping after each detected wave against Table 2 of the
                             study (experiment and seed SPH) with relative errors
  analysis.json              the same numbers, wave heights at G1-G3, run-up statistics, run cost
  lnec_gauges.png, lnec_pressure.png, lnec_overtopping.png, lnec_runup.png, lnec_snapshots.png

How waves are separated in the overtopping series (`overtopping_events`): the tank volume V(t) only
grows (the region is everything behind the crest's rear edge); its rate q = dV/dt is taken over a
sliding window of T/20. Samples with q above 5 % of the largest rate are "overtopping"; runs of them
closer than T/3 are one event as long as it spans at most 3T/4 (a trickle between two waves would
otherwise chain them into one); an event holding less than 10 % of the largest event's volume is
merged into the next event (a splash is not a wave). Wave n ends halfway between the end of event n
and the start of event n + 1 (the last one at the end of the record), and the cumulative volume after
wave n is V at that instant (mean of V over the T/10 before it: V = sum m/rho breathes with the density
of a splash). The study's W1..W6 are compared with the first six events; in a completed
run with fewer than six events the remaining waves added nothing (cumulative = final volume).
"""
import argparse
import csv
import glob
import json
import os
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lnec_scene  # noqa: E402
from flume_series import linear_theory, resolved_scene  # noqa: E402

PERIOD_S = lnec_scene.WAVE_PERIOD_S
RATE_WINDOW_S = PERIOD_S / 20.0
RATE_THRESHOLD_FRACTION = 0.05
MERGE_GAP_S = PERIOD_S / 3.0
MAX_EVENT_S = 0.75 * PERIOD_S   # a merged event never spans more: waves come one period apart
MIN_EVENT_FRACTION = 0.10


def reference_overtopping():
    """Table 2 of the study, cumulative (tests/data/lnec_overtopping.csv, provenance in its README)."""
    with open(os.path.join(REPO, "tests", "data", "lnec_overtopping.csv")) as f:
        rows = list(csv.DictReader(f))
    return ([float(r["experiment_cumulative_m3_per_m"]) for r in rows],
            [float(r["seed_sph_cumulative_m3_per_m"]) for r in rows])


def read_probes(run_dir):
    with open(os.path.join(run_dir, "probes.csv")) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if len(r) == len(header)]
    data = np.array([[float(v) for v in r] for r in rows]) if rows else np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def overtopping_events(t, volume):
    """Splits the tank-volume series into overtopping events; returns a list of dicts with start_s,
    end_s, split_s (end of the wave), cumulative_m3_per_m (V at split_s), peak_rate_s."""
    if len(t) < 3 or not np.any(volume > 0):
        return []
    v = np.maximum.accumulate(np.nan_to_num(volume))  # particles may bounce out briefly
    dt = np.median(np.diff(t))
    w = max(1, int(round(RATE_WINDOW_S / dt)))
    rate = np.zeros_like(v)
    rate[w:] = (v[w:] - v[:-w]) / (t[w:] - t[:-w])
    if rate.max() <= 0:
        return []
    active = rate > RATE_THRESHOLD_FRACTION * rate.max()
    events = []
    i = 0
    n = len(t)
    while i < n:
        if active[i]:
            j = i
            while j + 1 < n and active[j + 1]:
                j += 1
            start = t[max(0, i - w)]  # the rate looks back one window
            # A short gap joins runs of one wave, but a trickle between two waves must not chain
            # them into one event: the joined event stays shorter than MAX_EVENT_S.
            if (events and start - events[-1]["end_s"] < MERGE_GAP_S
                    and t[j] - events[-1]["start_s"] <= MAX_EVENT_S):
                events[-1]["end_s"] = t[j]
            else:
                events.append({"start_s": start, "end_s": t[j]})
            i = j + 1
        else:
            i += 1
    raw = np.nan_to_num(volume)

    def vol_at(x):
        # V_b = m_b / rho_b: the tank volume breathes with the density of a splash, so the volume
        # read at an instant is the mean of the raw series over the T/10 before it.
        sel = (t <= x) & (t >= x - PERIOD_S / 10.0)
        return float(np.mean(raw[sel])) if np.any(sel) else float(np.interp(x, t, raw))
    for e in events:
        e["volume_m3_per_m"] = vol_at(e["end_s"]) - vol_at(e["start_s"])
    largest = max(e["volume_m3_per_m"] for e in events)
    merged = []
    carry_start = None
    for k, e in enumerate(events):
        if e["volume_m3_per_m"] < MIN_EVENT_FRACTION * largest and k + 1 < len(events):
            carry_start = e["start_s"] if carry_start is None else carry_start
            continue
        if carry_start is not None:
            e["start_s"] = carry_start
            carry_start = None
        merged.append(e)
    for k, e in enumerate(merged):
        e["split_s"] = 0.5 * (e["end_s"] + merged[k + 1]["start_s"]) if k + 1 < len(merged) else float(t[-1])
        e["cumulative_m3_per_m"] = vol_at(e["split_s"])
        seg = (t >= e["start_s"]) & (t <= e["end_s"])
        e["peak_rate_s"] = float(t[seg][np.argmax(rate[seg])]) if np.any(seg) else e["start_s"]
    return merged


def overtopping_comparison(events, final_volume=float("nan")):
    """Cumulative per wave against Table 2. When a completed run has fewer than six events, the waves
    without an event added nothing: their cumulative is the final tank volume (`final_volume`, NaN for
    an unfinished run, whose later waves are unknown)."""
    exp, seed = reference_overtopping()
    rows = []
    for k in range(len(exp)):
        sim = events[k]["cumulative_m3_per_m"] if k < len(events) else final_volume
        rows.append({"wave": f"W{k + 1}", "simulated_m3_per_m": sim,
                     "experiment_m3_per_m": exp[k], "seed_sph_m3_per_m": seed[k],
                     "error_vs_experiment": (sim - exp[k]) / exp[k],
                     "error_vs_seed_sph": (sim - seed[k]) / seed[k],
                     "wave_end_s": events[k]["split_s"] if k < len(events) else float("nan")})
    return rows


def zero_up_crossing_heights(t, eta, t0, t1):
    """Heights (max - min between successive zero up-crossings) of the whole waves in [t0, t1]."""
    sel = (t >= t0) & (t <= t1) & np.isfinite(eta)
    ts, e = t[sel], eta[sel]
    if len(ts) < 4:
        return []
    e = e - np.mean(e)
    up = np.where((e[:-1] < 0) & (e[1:] >= 0))[0]
    return [float(e[a:b + 1].max() - e[a:b + 1].min()) for a, b in zip(up[:-1], up[1:])]


def linear_theory_of_the_case():
    return linear_theory(PERIOD_S, lnec_scene.DEPTH_M, lnec_scene.WAVE_HEIGHT_M)


def theory_window_s(x_m):
    """[start, end] of the comparison window at a gauge: from the arrival of the wave front at the
    group velocity after the ramp, for two periods (the structure's reflection overlaps at G2-G3)."""
    cg = linear_theory_of_the_case()["group_velocity_m_per_s"]
    start = x_m / cg + lnec_scene.DEFAULTS["ramp_duration_s"]
    return start, start + 2.0 * PERIOD_S


def stokes_second_order():
    """Crest and trough of a Stokes 2nd-order wave of height H (`flume theory`'s second harmonic a2)."""
    theory = linear_theory_of_the_case()
    H, a2 = lnec_scene.WAVE_HEIGHT_M, theory["stokes_second_harmonic_m"]
    return {"height_m": H, "crest_m": H / 2 + a2, "trough_m": -(H / 2 - a2), "a2_m": a2, "k_per_m": theory["k_per_m"]}


def wave_heights(series):
    out = {}
    for g in ("G1", "G2", "G3"):
        x = lnec_scene.GAUGES_X_M[g]
        t0, t1 = theory_window_s(x)
        hs = zero_up_crossing_heights(series["t_s"], series[f"{g}_m"], t0, t1)
        sel = (series["t_s"] >= t0) & (series["t_s"] <= t1)
        eta = series[f"{g}_m"][sel]
        out[g] = {"window_s": [t0, t1], "mean_height_m": float(np.mean(hs)) if hs else float("nan"),
                  "crest_m": float(np.nanmax(eta)) if np.any(np.isfinite(eta)) else float("nan")}
    return out


def snapshot_files(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, "snapshots", "particles_*.h5")))


def plot_all(run_dir, series, events, rows, manifest):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = series["t_s"]
    label = f"CoFlume SPH, d0 = {manifest.get('d0_m', float('nan')) * 1e3:.2f} mm"
    # Gauges.
    fig, axs = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    for ax, g in zip(axs, ("G1", "G2", "G3", "G4")):
        ax.plot(t, series[f"{g}_m"], lw=0.8, label=label)
        if g in ("G1", "G2", "G3"):
            t0, t1 = theory_window_s(lnec_scene.GAUGES_X_M[g])
            th = stokes_second_order()
            ax.axvspan(t0, t1, color="0.9")
            ax.axhline(th["crest_m"], color="k", ls=":", lw=0.8, label="Stokes 2nd order crest/trough")
            ax.axhline(th["trough_m"], color="k", ls=":", lw=0.8)
        ax.set_ylabel(f"{g} eta [m]")
        ax.grid(alpha=0.3)
    axs[0].legend(loc="upper left", fontsize=8)
    axs[0].set_title("Free surface at G1-G4 (the study's measured series are not in the reference data)")
    axs[-1].set_xlabel("t [s]")
    fig.tight_layout(); fig.savefig(os.path.join(run_dir, "lnec_gauges.png"), dpi=110); plt.close(fig)
    # Pressure.
    fig, axs = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    for ax, p in zip(axs, ("P1", "P2")):
        ax.plot(t, series[f"{p}_Pa"] / 1000.0, lw=0.7)
        ax.set_ylabel(f"{p} [kPa]"); ax.grid(alpha=0.3)
    axs[0].set_title("Pressure on the 2:3 face (study's series not in the reference data)")
    axs[-1].set_xlabel("t [s]")
    fig.tight_layout(); fig.savefig(os.path.join(run_dir, "lnec_pressure.png"), dpi=110); plt.close(fig)
    # Overtopping.
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    axs[0].plot(t, series["tank_m3_per_m"], label=label)
    for e in events:
        axs[0].axvline(e["split_s"], color="0.6", ls=":", lw=0.8)
    exp = [r["experiment_m3_per_m"] for r in rows]
    seed = [r["seed_sph_m3_per_m"] for r in rows]
    ends = [r["wave_end_s"] for r in rows]
    if all(np.isfinite(ends)):
        axs[0].plot(ends, exp, "ko", label="experiment, Table 2 (at our wave ends)")
        axs[0].plot(ends, seed, "s", mfc="none", color="C3", label="seed SPH, Table 2")
    axs[0].set_xlabel("t [s]"); axs[0].set_ylabel("tank volume [m3/m]"); axs[0].grid(alpha=0.3)
    axs[0].legend(fontsize=8); axs[0].set_title("Overtopping volume; dotted: wave separation")
    waves = np.arange(1, len(rows) + 1)
    axs[1].plot(waves, exp, "ko-", label="experiment")
    axs[1].plot(waves, seed, "s--", mfc="none", color="C3", label="seed SPH (d0 = 2.321 mm)")
    axs[1].plot(waves, [r["simulated_m3_per_m"] for r in rows], "^-", color="C0", label=label)
    axs[1].fill_between(waves, 0.85 * np.array(exp), 1.15 * np.array(exp), color="0.85", label="experiment +-15 %")
    axs[1].set_xticks(waves); axs[1].set_xticklabels([r["wave"] for r in rows])
    axs[1].set_ylabel("cumulative overtopping [m3/m]"); axs[1].grid(alpha=0.3); axs[1].legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(run_dir, "lnec_overtopping.png"), dpi=110); plt.close(fig)
    # Run-up.
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.plot(t, series["runup_m"], lw=0.8, label=label)
    for v, s in ((0.028, "seed mean 0.028 m"), (0.064, "seed max 0.064 m")):
        ax.axhline(v, ls="--", lw=0.8, color="C3")
        ax.text(t[0] if len(t) else 0, v, s, fontsize=7, va="bottom", color="C3")
    ax.set_xlabel("t [s]"); ax.set_ylabel("run-up above SWL [m]"); ax.grid(alpha=0.3)
    ax.set_title("Run-up on the face (max z of the 2 d0 band above the face, minus SWL; capped by the crest)")
    fig.tight_layout(); fig.savefig(os.path.join(run_dir, "lnec_runup.png"), dpi=110); plt.close(fig)
    plot_snapshots(run_dir, events, label)


def plot_snapshots(run_dir, events, label):
    import h5py
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    files = snapshot_files(run_dir)
    if not files:
        return
    times = []
    for f in files:
        with h5py.File(f, "r") as h:
            times.append(float(h.attrs["time_s"]))
    times = np.array(times)
    # Two instants half a period apart, ending at the peak of the third overtopping (or of the last one).
    if events:
        e = events[min(2, len(events) - 1)]
        wanted = [e["peak_rate_s"] - PERIOD_S / 2, e["peak_rate_s"]]
    else:
        wanted = [times[-1] - PERIOD_S / 2, times[-1]]
    picks = sorted(set(int(np.argmin(abs(times - w))) for w in wanted))
    fig, axs = plt.subplots(len(picks), 1, figsize=(10, 3.6 * len(picks)), squeeze=False)
    for ax, i in zip(axs[:, 0], picks):
        with h5py.File(files[i], "r") as h:
            xz = h["geometry"][...]
            role = h["role"][...]
            vel = h["velocity"][...]
            h_mass = h["mass"][...]
        box = (xz[:, 0] > 3.4) & (xz[:, 0] < 5.1)
        fl = box & (role == 0)
        speed = np.hypot(vel[fl, 0], vel[fl, 1])
        d0 = float(np.sqrt(np.median(h_mass) / 1000.0))  # mass = rho0 d0^2 per metre of width
        size = 0.5 * (d0 * 380.0) ** 2  # ~380 points per metre on this figure: dots about d0 across
        sc = ax.scatter(xz[fl, 0], xz[fl, 1], c=speed, s=size, cmap="viridis", vmin=0, vmax=2.0, lw=0)
        wl = box & (role != 0)
        ax.scatter(xz[wl, 0], xz[wl, 1], s=size, c="k", lw=0)
        ax.set_aspect("equal"); ax.set_xlim(3.4, 5.1); ax.set_ylim(-0.02, 0.72)
        ax.set_title(f"t = {times[i]:.2f} s ({label})"); ax.set_ylabel("z [m]")
        fig.colorbar(sc, ax=ax, label="|u| [m/s]", shrink=0.8)
    axs[-1, 0].set_xlabel("x [m]")
    fig.tight_layout(); fig.savefig(os.path.join(run_dir, "lnec_snapshots.png"), dpi=110); plt.close(fig)


def analyse(run_dir, plots=True, flume=None):
    series = read_probes(run_dir)
    with open(os.path.join(run_dir, "manifest.json")) as f:
        manifest = json.load(f)
    manifest["d0_m"] = float(resolved_scene(os.path.join(run_dir, "scene.yaml"), flume)["d0_m"])
    t = series["t_s"]
    events = overtopping_events(t, series["tank_m3_per_m"]) if len(t) else []
    completed = manifest.get("status") == "completed"
    final_v = (float(np.mean(series["tank_m3_per_m"][t >= t[-1] - PERIOD_S / 10.0]))
               if (len(t) and completed) else float("nan"))
    rows = overtopping_comparison(events, final_v)
    runup = series["runup_m"][np.isfinite(series["runup_m"])] if len(t) else np.array([])
    result = {
        "run_dir": os.path.abspath(run_dir),
        "status": manifest.get("status"),
        "d0_m": manifest.get("d0_m"),
        "particles": manifest.get("particles"),
        "steps": manifest.get("steps"),
        "simulated_time_s": float(t[-1]) if len(t) else 0.0,
        "wall_time_s": manifest.get("wall_s"),
        "mean_dt_s": manifest.get("mean_dt_s"),
        "overtopping_events": events,
        "overtopping": rows,
        "final_volume_m3_per_m": float(series["tank_m3_per_m"][-1]) if len(t) else float("nan"),
        "wave_heights": wave_heights(series) if len(t) else {},
        "stokes_second_order": stokes_second_order(),
        "runup_m": {"mean_after_4s": float(np.mean(series["runup_m"][(t > 4) & np.isfinite(series["runup_m"])]))
                    if np.any(t > 4) else float("nan"),
                    "max": float(runup.max()) if len(runup) else float("nan")},
    }
    with open(os.path.join(run_dir, "overtopping_per_wave.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["wave", "wave_end_s", "simulated_cumulative_m3_per_m", "experiment_cumulative_m3_per_m",
                    "seed_sph_cumulative_m3_per_m", "error_vs_experiment", "error_vs_seed_sph"])
        for r in rows:
            w.writerow([r["wave"], f"{r['wave_end_s']:.4f}", f"{r['simulated_m3_per_m']:.5f}",
                        r["experiment_m3_per_m"], r["seed_sph_m3_per_m"],
                        f"{r['error_vs_experiment']:.4f}", f"{r['error_vs_seed_sph']:.4f}"])
    with open(os.path.join(run_dir, "analysis.json"), "w") as f:
        json.dump(result, f, indent=1, default=float)
    if plots and len(t):
        plot_all(run_dir, series, events, rows, manifest)
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--flume", help="the flume that reads the run's scene (default: the build tree's, else PATH's)")
    a = ap.parse_args()
    r = analyse(a.run_dir, plots=not a.no_plots, flume=a.flume)
    print(f"{r['run_dir']}: status {r['status']}, {r['particles']} particles, {r['steps']} steps, "
          f"t = {r['simulated_time_s']:.2f} s, wall {r['wall_time_s']} s")
    print("wave  end[s]  sim      exp      seed     err_exp  err_seed")
    for row in r["overtopping"]:
        print(f"{row['wave']:4s}  {row['wave_end_s']:6.2f}  {row['simulated_m3_per_m']:.5f}  "
              f"{row['experiment_m3_per_m']:.4f}   {row['seed_sph_m3_per_m']:.4f}   "
              f"{100 * row['error_vs_experiment']:+6.1f}%  {100 * row['error_vs_seed_sph']:+6.1f}%")


if __name__ == "__main__":
    main()
