#!/usr/bin/python3
"""Where a real run's wall time goes: N steps of a scene as `flume run` takes them (probes, diagnostics,
snapshots, monitors, checkpoints, the controller), from the manifest's `profile` (docs/outputs.md),
beside the bare SPH step of the same states (the profile's solver_step) and its parts.

  scripts/run_profile.py [--flume build/flume] [--steps N] [--threads T] SCENE.yaml ...
  scripts/run_profile.py --from-checkpoint RUN_DIR [--steps N]   # the state a run's checkpoint holds

A scene runs from its start into a temporary folder. --from-checkpoint continues a copy of RUN_DIR (the
folder itself is not touched) from its checkpoint: a later, breaking state costs more per particle
than still water. A completed run's copy is marked stopped so that its last checkpoint can be
continued; the copy is removed afterwards. Prints one table per case.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def show(label, run_dir):
    m = json.loads((run_dir / "manifest.json").read_text())
    p = m["profile"]
    wall, steps, particles = p["wall_s"], p["steps"], m.get("particles") or 0
    print(f"{label}: {particles} particles, {m['threads']} threads, {steps} steps, {wall:.2f} s, "
          f"{particles * steps / wall / 1e6:.2f} M particle-steps/s, run / bare step {p['run_over_bare_step']:.4f}")
    for name, seconds in sorted(p["phases_s"].items(), key=lambda kv: -kv[1]):
        print(f"  {name:24s} {seconds:9.3f} s {100 * seconds / wall:7.2f} %")
    step = p["phases_s"]["solver_step"]
    for name, seconds in p["solver_step_parts_s"].items():
        print(f"    solver_step/{name:22s} {seconds:9.3f} s {100 * seconds / step:7.2f} % of the step")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*", help="scene files, each run from its start")
    parser.add_argument("--from-checkpoint", action="append", default=[], help="a run folder with a checkpoint")
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--threads", type=int, default=0, help="0: the scene's or all cores")
    parser.add_argument("--flume", default=str(ROOT / "build" / "flume"))
    args = parser.parse_args()
    if not args.scenes and not args.from_checkpoint:
        parser.error("give a scene or --from-checkpoint RUN_DIR")
    common = ["--stop-after-steps", str(args.steps), "--quiet"]
    if args.threads > 0:
        common += ["--threads", str(args.threads)]
    with tempfile.TemporaryDirectory(prefix="coflume_profile_") as tmp:
        tmp = pathlib.Path(tmp)
        for i, scene in enumerate(args.scenes):
            out = tmp / f"scene{i}"
            subprocess.run([args.flume, "run", scene, "--out", str(out)] + common, check=True)
            show(scene, out)
        for i, run in enumerate(args.from_checkpoint):
            source = pathlib.Path(run)
            if not (source / "checkpoint.bin").exists():
                sys.exit(f"{run}: no checkpoint.bin to continue from")
            copy = tmp / f"resume{i}"
            shutil.copytree(source, copy)
            manifest = json.loads((copy / "manifest.json").read_text())
            if manifest.get("status") == "completed":
                manifest["status"] = "stopped"  # the copy only: continue its last checkpoint
                (copy / "manifest.json").write_text(json.dumps(manifest, indent=1))
            resume = [args.flume, "run", "--resume", str(copy), "--stop-after-steps", str(args.steps), "--quiet"]
            if args.threads > 0:
                resume += ["--threads", str(args.threads)]
            subprocess.run(resume, check=True)
            show(f"{run} from its checkpoint at {manifest['checkpoint']['time_s']:.3f} s", copy)


if __name__ == "__main__":
    main()
