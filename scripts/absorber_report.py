#!/usr/bin/python3
"""The absorber report card of a flume run: one JSON and one PNG saying how the absorbing wavemaker did.

  scripts/absorber_report.py RUN_DIR [--from-s T0] [--to-s T1] [--flume build/flume]

It runs `flume reflection RUN_DIR --absorber` (the paddle's own R(f) beside the design's analytic |R|,
the paddle's drift and stroke use) and, when the scene has two or more surface_elevation gauges,
`flume reflection RUN_DIR --spectral` (the incident H_m0 at the gauges against the target), reads the
run's diagnostics for the budget (SPH: fluid mass and mechanical energy; the modal flume: its wave
energy) over the same window, and writes

  RUN_DIR/absorber_report.json  {incident, absorber, paddle, budget, window_s}
  RUN_DIR/absorber_report.png   |R(f)| measured and analytic over the arriving spectrum; the incident
                                spectrum; the paddle and its one-period running mean against the
                                nominal stroke; the budget series.

Both files are written whole (a temporary file renamed over the old one).
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def write_atomically(path, write):
    tmp = path.with_name(path.name + ".tmp")
    write(tmp)
    os.replace(tmp, path)


def window_args(args):
    extra = []
    if args.from_s is not None:
        extra += ["--from-s", repr(args.from_s)]
    if args.to_s is not None:
        extra += ["--to-s", repr(args.to_s)]
    return extra


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--from-s", type=float)
    parser.add_argument("--to-s", type=float)
    parser.add_argument("--flume", default=str(ROOT / "build" / "flume"))
    args = parser.parse_args()
    run = pathlib.Path(args.run_dir)

    done = subprocess.run([args.flume, "reflection", str(run), "--absorber"] + window_args(args),
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"absorber_report: flume reflection --absorber failed: {done.stderr.strip()}")
    absorber = json.loads((run / "absorber_reflection.json").read_text())
    spectrum = read_csv(run / "absorber_reflection.csv")
    t0, t1 = absorber["window_s"]

    incident, incident_spectrum = None, None
    spectral = subprocess.run([args.flume, "reflection", str(run), "--spectral", "--from-s", repr(t0), "--to-s", repr(t1)],
                              capture_output=True, text=True)
    if spectral.returncode in (0, 3):  # 3: the JSON and CSV are written, only its own PNG is missing
        separation = json.loads((run / "reflection.json").read_text())
        target = absorber["target"]
        wanted = target.get("significant_height_m", target.get("height_m"))
        incident = {"hm0_m": separation["incident"]["hm0_m"], "target_m": wanted,
                    "error": separation["incident"]["hm0_m"] / wanted - 1.0 if wanted else None,
                    "tp_s": separation["incident"]["tp_s"],
                    "gauges": [g["name"] for g in separation["gauges"]],
                    "structure_bulk_reflection": separation["bulk_reflection_coefficient"]}
        incident_spectrum = read_csv(run / "reflection_spectrum.csv")
    else:
        incident = {"note": "no incident H_m0: " + (spectral.stderr.strip() or "flume reflection --spectral failed")}

    diagnostics = read_csv(run / "diagnostics.csv")
    t = diagnostics["t_s"]
    inside = [i for i, v in enumerate(t) if t0 <= v <= t1]
    budget = {"window_s": [t0, t1]}
    if "fluid_mass_kg_per_m" in diagnostics:
        mass = [diagnostics["fluid_mass_kg_per_m"][i] for i in inside]
        energy = [diagnostics["kinetic_energy_J_per_m"][i] + diagnostics["potential_energy_J_per_m"][i] for i in inside]
        budget.update({"fluid_mass_change": mass[-1] / mass[0] - 1.0,
                       "mechanical_energy_J_per_m": {"start": energy[0], "end": energy[-1], "max": max(energy)}})
    elif "wave_energy_J_per_m" in diagnostics:
        energy = [diagnostics["wave_energy_J_per_m"][i] for i in inside]
        budget["wave_energy_J_per_m"] = {"start": energy[0], "end": energy[-1], "max": max(energy)}
    report = {"window_s": [t0, t1], "incident": incident,
              "absorber": {k: absorber[k] for k in ("bulk_reflection_coefficient", "bulk_reflection_analytic_with_hold",
                                                      "largest_difference_from_analytic_in_band", "bulk_band_hz")},
              "paddle": absorber["paddle"], "budget": budget}
    write_atomically(run / "absorber_report.json", lambda p: p.write_text(json.dumps(report, indent=2) + "\n"))

    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    lo, hi = absorber["bulk_band_hz"]
    f = spectrum["f_hz"]
    keep = [i for i, v in enumerate(f) if 0.5 * lo <= v <= 1.5 * hi and spectrum["singular"][i] == 0]
    a = ax[0][0]
    a.plot([f[i] for i in keep], [spectrum["R"][i] for i in keep], ".", ms=3, label="measured R(f)")
    a.plot([f[i] for i in keep], [spectrum["R_analytic_with_hold"][i] for i in keep], "-", label="design, with the hold")
    a.axvspan(lo, hi, color="0.9", zorder=0, label="arriving density > 5 % of peak")
    a.set(xlabel="f [Hz]", ylabel="|R|", title=f"absorber: K_r {absorber['bulk_reflection_coefficient']:.4f} measured, "
          f"{absorber['bulk_reflection_analytic_with_hold']:.4f} designed")
    a.set_ylim(0, max(0.3, 1.2 * max(spectrum["R_analytic_with_hold"][i] for i in keep)))
    a.legend(fontsize=8)
    a = ax[0][1]
    if incident_spectrum:
        a.plot(incident_spectrum["f_hz"], incident_spectrum["S_incident_m2_per_hz"], label="incident (gauges)")
        title = f"incident H_m0 {incident['hm0_m']:.4f} m against {incident['target_m']:.4f} m"
    else:
        title = "incident: " + incident["note"][:60]
    a.plot(f, spectrum["S_incoming_m2_per_hz"], label="arriving at the paddle")
    a.set(xlabel="f [Hz]", ylabel="S [m^2/Hz]", xlim=(0, 3 * hi), title=title)
    a.legend(fontsize=8)
    a = ax[1][0]
    exchange = read_csv(run / "exchange.csv")
    te, x = exchange["t_s"], exchange["controller.paddle_x_m"]
    p = absorber["paddle"]
    a.plot(te, x, lw=0.3, label="paddle X")
    step = (te[-1] - te[0]) / max(1, len(te) - 1)
    for periods, width in ((1, 0.6), (10, 1.2)):
        span = max(1, round(periods * p["running_mean_period_s"] / step))
        cumulative = [0.0]
        for v in x:
            cumulative.append(cumulative[-1] + v)
        mean = [(cumulative[i + 1] - cumulative[max(0, i + 1 - span)]) / min(span, i + 1) for i in range(len(x))]
        a.plot(te, mean, lw=width, label=f"mean over {periods} period(s)")
    for sign in (-1, 1):
        a.axhline(sign * p["nominal_stroke_m"] / 2, color="k", lw=0.5, ls="--")
    a.set(xlabel="t [s]", ylabel="X [m]",
          title=f"paddle: mean up to {1e3 * p['largest_running_mean_m']:.1f} mm (1 period), "
          f"{1e3 * p['largest_mean_over_10_periods_m']:.1f} mm (10); stroke {1e3 * p['nominal_stroke_m']:.1f} mm")
    a.legend(fontsize=8)
    a = ax[1][1]
    if "fluid_mass_kg_per_m" in diagnostics:
        e = [diagnostics["kinetic_energy_J_per_m"][i] + diagnostics["potential_energy_J_per_m"][i] for i in range(len(t))]
        a.plot(t, e, label="mechanical energy [J/m]")
        a.set(title=f"budget: fluid mass change {100 * budget['fluid_mass_change']:.3g} %")
    else:
        a.plot(t, diagnostics["wave_energy_J_per_m"], label="wave energy [J/m]")
        a.set(title="budget: the modal flume's wave energy")
    a.axvspan(t0, t1, color="0.93", zorder=0)
    a.set(xlabel="t [s]")
    a.legend(fontsize=8)
    fig.suptitle(f"{run.name}: absorber report card")
    fig.tight_layout()
    write_atomically(run / "absorber_report.png", lambda path: fig.savefig(path, dpi=110, format="png"))
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
