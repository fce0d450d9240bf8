#!/usr/bin/python3
"""Rank absorbing-controller designs for a JONSWAP sea: each row of a design table runs `flume controller`
(analytic |R|, packets absorbed in the modal flume surrogate, the spectrum-weighted K_r, the drift under a
gauge bias), the designs in parallel, and the table comes back sorted by bulk K_r, then by drift.

  scripts/controller_sweep.py DESIGNS.csv --depth-m H --jonswap-tp-s TP --out DIR [--jobs N]
                              [--jonswap-gamma G] [--steps-per-period N] [--kh-count N] [--flume PATH]

DESIGNS.csv: a header row `name,<option>,<option>,...` whose options are `flume controller` options
without their dashes (filter, rational-fit-order, drift, corner-period-s, damping-ratio, fold-period-s,
gauge-distance-m, compensate-gauge-distance, numerator, denominator, ...), then one design per row; an
empty cell leaves that option at its default (flume controller --help). A bad table (no name column, an
empty or repeated name, a row with the wrong number of cells) stops the sweep before anything runs,
naming the file, line and column; a design `flume controller` refuses is reported with its message.

Writes DIR/<name>/ (each design's controller_analytic.csv, controller_measured.csv, controller.png,
controller_spectral.json, controller_drift.json) and DIR/ranking.csv with columns
  rank,name,stable,K_r_with_hold,K_r_continuous,drift_mm_per_mm,max_R_packets,max_packet_minus_predicted,options
(K_r: sqrt(int |R|^2 S df / int S df) over 0.5-3 f_p; drift: the paddle's largest mean excursion per mm of
constant gauge bias, the controller alone; max_R_packets: the largest packet |R| measured in the
surrogate over the kh of 0.5-3 f_p; max_packet_minus_predicted: how far the packets are from the
formula with the hold, the check that the design behaves as analysed; stable: false when a packet came
back larger than it went in, i.e. the sampled loop is unstable at some kh; such designs rank last), and
prints the ranking.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
FLAGS = {"compensate-gauge-distance", "skip-surrogate"}  # options without a value: a cell "true" sets them


def read_designs(path):
    """The design table as a list of (name, {option: value}); exits naming file, line, column on errors."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0] or rows[0][0].strip() != "name":
        sys.exit(f"{path}:1: the first column must be 'name' (header row: name,<flume controller option>,...)")
    header = [h.strip() for h in rows[0]]
    for column, option in enumerate(header[1:], start=2):
        if not option or option.startswith("-") or option in ("depth-m", "out", "jonswap-tp-s"):
            sys.exit(f"{path}:1: column {column} '{option}' is not a design option "
                     "(give flume controller options without dashes; depth, sea and output are the sweep's)")
    designs, seen = [], set()
    for line, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            sys.exit(f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
        name = row[0].strip()
        if not name or "/" in name or name in seen:
            sys.exit(f"{path}:{line}: column 1: design name '{name}' is empty, contains '/' or repeats")
        seen.add(name)
        options = {header[i]: row[i].strip() for i in range(1, len(header)) if row[i].strip()}
        designs.append((name, options))
    if not designs:
        sys.exit(f"{path}: no designs")
    return designs


def kh_of(flume, frequency_hz, depth_m):
    out = subprocess.run([flume, "theory", "--period-s", repr(1.0 / frequency_hz), "--depth-m", repr(depth_m),
                          "--height-m", "0.01"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["kh"]


def run_design(args, name, options, kh_band):
    out = pathlib.Path(args.out) / name
    command = [args.flume, "controller", "--depth-m", repr(args.depth_m), "--out", str(out),
               "--jonswap-tp-s", repr(args.jonswap_tp_s), "--jonswap-gamma", repr(args.jonswap_gamma),
               "--steps-per-period", repr(args.steps_per_period), "--kh-min", repr(kh_band[0]),
               "--kh-max", repr(kh_band[1]), "--kh-count", str(args.kh_count)]
    for option, value in options.items():
        if option in FLAGS:
            if value.lower() in ("true", "1", "yes"):
                command.append("--" + option)
        else:
            command += ["--" + option, value]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode not in (0, 3):  # 3: the CSVs and JSONs are written, only the PNG is missing
        return name, options, None, (done.stderr.strip() or done.stdout.strip())
    spectral = json.loads((out / "controller_spectral.json").read_text())
    drift = json.loads((out / "controller_drift.json").read_text())
    with open(out / "controller_measured.csv", newline="") as f:
        packets = list(csv.DictReader(f))
    measured = [float(p["R_measured"]) for p in packets]
    deviation = [abs(float(p["R_measured"]) - float(p["R_predicted"])) for p in packets]
    result = {
        # A packet that comes back larger than it went in (or not finite) means the sampled loop is
        # unstable at that kh: the analytic K_r then says nothing about the design.
        "stable": all(math.isfinite(r) and r <= 1.05 for r in measured),
        "K_r_with_hold": spectral["K_r_with_hold"],
        "K_r_continuous": spectral["K_r_continuous"],
        "drift_mm_per_mm": drift["peak_excursion_m"] / drift["bias_m"],
        "max_R_packets": max(measured),
        "max_packet_minus_predicted": max(deviation),
    }
    return name, options, result, None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("designs")
    parser.add_argument("--depth-m", type=float, required=True)
    parser.add_argument("--jonswap-tp-s", type=float, required=True)
    parser.add_argument("--jonswap-gamma", type=float, default=3.3)
    parser.add_argument("--steps-per-period", type=float, default=100.0)
    parser.add_argument("--kh-count", type=int, default=5, help="packets per design over the sea's kh band")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", required=True)
    parser.add_argument("--flume", default=str(ROOT / "build" / "flume"))
    args = parser.parse_args()
    designs = read_designs(args.designs)
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    kh_band = (kh_of(args.flume, 0.5 / args.jonswap_tp_s, args.depth_m), kh_of(args.flume, 3.0 / args.jonswap_tp_s, args.depth_m))
    results, failures = [], []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = [pool.submit(run_design, args, name, options, kh_band) for name, options in designs]
        for future in futures:
            name, options, result, error = future.result()
            if error is not None:
                failures.append((name, error))
            else:
                results.append((name, options, result))
    results.sort(key=lambda r: (not r[2]["stable"], r[2]["K_r_with_hold"], r[2]["drift_mm_per_mm"]))
    ranking = pathlib.Path(args.out) / "ranking.csv"
    columns = ["K_r_with_hold", "K_r_continuous", "drift_mm_per_mm", "max_R_packets", "max_packet_minus_predicted"]
    with open(ranking, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["rank", "name", "stable"] + columns + ["options"])
        for rank, (name, options, result) in enumerate(results, start=1):
            writer.writerow([rank, name, str(result["stable"]).lower()] + [f"{result[c]:.6g}" for c in columns]
                            + [" ".join(f"--{k} {v}" for k, v in options.items())])
    print(f"JONSWAP T_p = {args.jonswap_tp_s} s, gamma {args.jonswap_gamma}, h = {args.depth_m} m "
          f"(packets at kh {kh_band[0]:.3g}-{kh_band[1]:.3g}); {ranking}")
    print(f"{'rank':>4} {'design':24s} {'K_r (hold)':>10} {'K_r':>8} {'mm/mm bias':>10} {'max |R| pk':>10} {'pk - pred':>9}")
    for rank, (name, options, r) in enumerate(results, start=1):
        if not r["stable"]:
            print(f"{rank:4d} {name:24s} UNSTABLE in the surrogate (a packet came back {r['max_R_packets']:.3g} times larger)")
            continue
        print(f"{rank:4d} {name:24s} {r['K_r_with_hold']:10.4f} {r['K_r_continuous']:8.4f} {r['drift_mm_per_mm']:10.1f} "
              f"{r['max_R_packets']:10.4f} {r['max_packet_minus_predicted']:9.4f}")
    for name, error in failures:
        print(f"design '{name}' failed: {error}", file=sys.stderr)
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
