#!/usr/bin/python3
"""Runs the LNEC breakwater case at a resolution and analyses it against the seed study.

  /usr/bin/python3 scripts/lnec_run.py --d0 0.014 --out runs/lnec_h10 [--threads 1] [--absorption]
        [--second-order] [--crest-z 0.42] [--end-time 12] [--set 'physics.walls={name: mdbc_walls}' ...]

Writes the scene (scripts/lnec_scene.py) to OUT/scene_input.yaml, runs `flume run` (with the --set
settings given) into OUT/run
(all of flume's outputs: probes.csv with G1-G4, P1, P2, tank, runup; manifest.json; snapshots), then
scripts/lnec_analyse.py OUT/run: overtopping_per_wave.csv (cumulative per wave against both columns of
Table 2), analysis.json and the PNG plots. A completed OUT/run is not run again (delete it to rerun).
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import lnec_analyse  # noqa: E402
import lnec_scene  # noqa: E402
from flume_series import set_arguments  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d0", type=float, default=lnec_scene.SEED_D0_M, help="particle spacing [m] (H/d0 = 0.14/d0)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--absorption", action="store_true", help="active absorption (rational fit) + drift loop")
    ap.add_argument("--second-order", action="store_true", help="Madsen (1971) second-order paddle motion")
    ap.add_argument("--crest-z", type=float, default=lnec_scene.DEFAULTS["crest_z_m"])
    ap.add_argument("--end-time", type=float, default=lnec_scene.END_TIME_S)
    ap.add_argument("--snapshot-interval", type=float, default=0.25)
    ap.add_argument("--flume", default=os.path.join(os.path.dirname(HERE), "build", "flume"))
    ap.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                    help="passed to flume run --set (repeatable), e.g. 'physics.walls={name: mdbc_walls}'")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    scene = os.path.join(a.out, "scene_input.yaml")
    with open(scene, "w") as f:
        f.write(lnec_scene.scene_text({"d0_m": a.d0, "absorption": a.absorption, "crest_z_m": a.crest_z,
                                       "end_time_s": a.end_time, "snapshot_interval_s": a.snapshot_interval,
                                       "signal": "regular_second_order" if a.second_order else "regular"}))
    run = os.path.join(a.out, "run")
    man = os.path.join(run, "manifest.json")
    done = os.path.exists(man) and json.load(open(man)).get("status") == "completed"
    if not done:
        rc = subprocess.call([a.flume, "run", scene, *set_arguments(a.set), "--out", run, "--overwrite", "--threads", str(a.threads)])
        if rc != 0:
            sys.exit(f"lnec_run: flume run failed (exit {rc}); see {man}")
    sys.argv = ["lnec_analyse.py", run]
    lnec_analyse.main()


if __name__ == "__main__":
    main()
