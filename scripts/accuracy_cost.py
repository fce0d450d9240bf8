#!/usr/bin/python3
"""What accuracy costs in the LNEC breakwater case: a resolution study and a physics-options sweep.

Every point is one `flume run` process, in STUDY/<point>/ (scene.yaml input, run/ the flume output,
log.txt). Its scene is the LNEC scene that scripts/lnec_scene.py writes for its resolution with the
physics of its base and option laid over it by flume's own composition (`base:` files): the bases and
options are the table scripts/accuracy_study.yaml. A point's command is one shell line
that does nothing when run/manifest.json says "completed", resumes the run from its checkpoint when it
has one and did not fail (`flume run --resume`: the same result as an uninterrupted run), and
otherwise clears run/ and starts again, so the study is resumable, a stopped point loses at most the
time since its last checkpoint (10 min of wall time by default), and points already done are skipped. The same lines go to
STUDY/commands.txt and STUDY/slurm_array.sh (one array task per line), and `collect` reads the results
the same way whichever ran them. STUDY/study.json keeps the settings the folder was planned with
(--base, --partial-h, --partial-time, --end-time, --options-h, --snapshot-interval): a later plan, run or
collect that leaves one out takes the folder's, and one that asks for another value is refused, since
`run` re-plans the scenes before it starts them (one study folder per setting); a plan that would change
a point the folder already holds (its point.json) is refused before anything is written.

  accuracy_cost.py plan    --study DIR            # write scenes, commands.txt, slurm_array.sh
  accuracy_cost.py run     --study DIR --jobs N [--only NAME ...]
  accuracy_cost.py collect --study DIR [--doc docs/accuracy_cost.md]

Points (names): res_H10, res_H15, res_H20, res_H30, res_H40 (H/d0 = 10 ... 40, full 12 s), res_H60
(partial: `--partial-time` simulated seconds; the full cost is extrapolated from its throughput and
labelled so; `--partial-h` with no value runs it for the full time too), and at `--options-h` the options: opt_shepard_all, opt_shepard_near, opt_delta_sph,
opt_wendland, opt_cubic, opt_artificial, opt_laminar, opt_symplectic, opt_hardened_walls,
opt_wendland_h16, opt_quadratic_h13, opt_wendland_h16_hardened, opt_kgc_hardened,
opt_dynamic_corrected, opt_dynamic_corrected_rho06, opt_repulsive_corrected (the baseline is res_H<options-h>).
With `--base repulsive_corrected` (or repulsive_corrected_cubic, dynamic_corrected, adami_corrected) the resolution points run that physics instead
of the seed's, and the options are the sweep opt_continuity, opt_shepard_all, opt_shepard_near,
opt_wendland, opt_cubic, opt_artificial, opt_laminar, opt_symplectic, opt_float_pairs (the pair
arithmetic in float), each one section changed from the base, and opt_hybrid (SPH only behind 2.5 m,
the modal linear flume in front: `fluid: hybrid`); use one study folder per base.
A point that has not completed (interrupted, or still running) is reported with the throughput of its
last progress line and an extrapolated cost.
"""
import argparse
import csv
import json
import math
import os
import re
import shlex
import signal
import subprocess
import sys
import time

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import lnec_analyse  # noqa: E402
import lnec_scene  # noqa: E402
from flume_series import default_flume  # noqa: E402

RESOLUTIONS_FULL = [10, 15, 20, 30, 40]
RESOLUTIONS_PARTIAL = [60]
SEED_WALL_H = 204.0  # the study's run: 204 h on one i7 930 core
# The study's bases and options: scene fragments that flume composes over the LNEC scene.
STUDY_TABLE = os.path.join(HERE, "accuracy_study.yaml")


def load_table(path=STUDY_TABLE):
    with open(path) as f:
        table = yaml.safe_load(f)
    for name, b in table["bases"].items():
        if b.get("over") is not None and b["over"] not in table["bases"]:
            raise SystemExit(f"{path}: bases.{name}.over: expected one of the bases ({', '.join(table['bases'])}), "
                             f"got '{b['over']}'")
    return table


TABLE = load_table()
BASES = TABLE["bases"]


def base_chain(base_name):
    """The bases from the lowest (laid over the seed scene) to base_name."""
    chain = []
    while base_name is not None:
        if base_name in chain:
            raise SystemExit(f"{STUDY_TABLE}: bases.{base_name}.over: a cycle of bases")
        chain.insert(0, base_name)
        base_name = BASES[base_name].get("over")
    return chain


def options_for(base_name):
    """The options of a base: name -> the physics fragment laid over it."""
    return TABLE["options"]["seed" if base_name == "seed" else "sweep"]


def physics_layers(base_name, option=None):
    """What a point lays over the seed scene, bottom first: its base's fragments and its option's. This
    is the physics a point is known by (in point.json and the result store); flume composes it."""
    layers = [BASES[b]["physics"] for b in base_chain(base_name) if BASES[b]["physics"]]
    return layers + ([option] if option else [])


def option_keys(option):
    """The scene keys an option lays over its base: its physics sections under `physics:`, and the keys of
    its `scene:` entry (another fluid, say: `fluid: hybrid`) at the top level as they are."""
    option = dict(option or {})
    keys = dict(option.pop("scene", None) or {})
    if option:
        keys["physics"] = option
    return keys


PROGRESS_RE = re.compile(r"t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s .*steps (\d+) .* wall (\S+)")


def points(args):
    pts = []
    base = physics_layers(args.base)
    partial = getattr(args, "partial_h", RESOLUTIONS_PARTIAL)
    for r in RESOLUTIONS_FULL + RESOLUTIONS_PARTIAL:
        pts.append({"name": f"res_H{r}", "h_over_d0": r, "kind": "resolution", "partial": r in partial,
                    "physics": base})
    for name, option in options_for(args.base).items():
        pts.append({"name": name, "h_over_d0": args.options_h, "kind": "option", "partial": False,
                    "option": option, "physics": physics_layers(args.base, option)})
    for p in pts:
        p["base"] = args.base
        p["d0_m"] = lnec_scene.WAVE_HEIGHT_M / p["h_over_d0"]
        p["end_time_s"] = args.partial_time if p["partial"] else args.end_time
    if getattr(args, "only", None):
        unknown = sorted(set(args.only) - {p["name"] for p in pts})
        if unknown:
            raise SystemExit(f"--only: no point named {', '.join(unknown)} with --base {args.base} "
                             f"(points: {', '.join(p['name'] for p in pts)})")
        pts = [p for p in pts if p["name"] in args.only]
    return pts


def point_command(study, p, flume, threads):
    d = os.path.join(study, p["name"])
    run = os.path.join(d, "run")
    q = shlex.quote
    log = q(os.path.join(d, "log.txt"))
    return (f"grep -qs '\"status\": \"completed\"' {q(run)}/manifest.json || "
            f"{{ if [ -f {q(run)}/checkpoint.bin ] && ! grep -qs '\"status\": \"failed\"' {q(run)}/manifest.json; "
            f"then {q(flume)} run --resume {q(run)} --threads {threads} >> {log} 2>&1; "
            f"else rm -rf {q(run)} && {q(flume)} run {q(os.path.join(d, 'scene.yaml'))} --out {q(run)} "
            f"--threads {threads} > {log} 2>&1; fi; }}")


def write_if_changed(path, text):
    if not os.path.exists(path) or open(path).read() != text:
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)


class _PlainDumper(yaml.SafeDumper):
    """Writes a fragment the table shares with others (a YAML alias there) out in full."""
    def ignore_aliases(self, data):
        return True


def fragment_text(base_file, fragment, about):
    """A scene file that builds on base_file (a path relative to the file) with these keys over it."""
    text = f"# {about} (scripts/accuracy_study.yaml; written by scripts/accuracy_cost.py plan)\n"
    text += f"base: {base_file}\n"
    if fragment:
        text += yaml.dump(fragment, Dumper=_PlainDumper, default_flow_style=False, sort_keys=False)
    return text


def write_layers(study, base_name, h_over_d0, snapshot_interval):
    """STUDY/layers/lnec_H<r>.yaml (the seed scene at H/d0 = r) and one file per base of the chain, each on
    the one below; returns the path of the top one."""
    layers = os.path.join(study, "layers")
    os.makedirs(layers, exist_ok=True)
    below = f"lnec_H{h_over_d0}.yaml"
    write_if_changed(os.path.join(layers, below), lnec_scene.scene_text(
        {"d0_m": lnec_scene.WAVE_HEIGHT_M / h_over_d0, "end_time_s": lnec_scene.END_TIME_S,
         "snapshot_interval_s": snapshot_interval}))
    for b in base_chain(base_name):
        if not BASES[b]["physics"]:
            continue
        name = f"{b}_H{h_over_d0}.yaml"
        write_if_changed(os.path.join(layers, name),
                         fragment_text(below, {"physics": BASES[b]["physics"]}, f"base {b}: {BASES[b]['about']}"))
        below = name
    return os.path.join(layers, below)


# The settings that shape a study's scenes, with their defaults. A study folder keeps the ones it was
# planned with in STUDY/study.json: `run` re-plans before it starts the points, and `collect` lists them,
# so a later command that left --base out would otherwise rewrite the scenes with the seed's physics.
STUDY_SETTINGS = {"base": "seed", "partial_h": RESOLUTIONS_PARTIAL, "partial_time": 0.1,
                  "end_time": lnec_scene.END_TIME_S, "options_h": 10, "snapshot_interval": 0.5}
STUDY_FILE = "study.json"


def study_settings_on_disk(study):
    """The settings a study folder was planned with: STUDY/study.json, else (a folder planned before the
    file existed) the base its points' point.json files name; {} for a new folder."""
    path = os.path.join(study, STUDY_FILE)
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    bases = set()
    if os.path.isdir(study):
        for name in sorted(os.listdir(study)):
            pj = os.path.join(study, name, "point.json")
            if os.path.exists(pj):
                with open(pj) as f:
                    bases.add(json.load(f).get("base", "seed"))
    if len(bases) > 1:
        raise SystemExit(f"{study}: its points' point.json files name several bases ({', '.join(sorted(bases))}); "
                         f"a study folder holds one base: split it, or plan into another --study folder")
    return {"base": bases.pop()} if bases else {}


def refuse_replanned_points(study, pts):
    """Stops before anything is written when a point the folder already holds would get another scene:
    its point.json differs from the new plan in STORE_KEYS (base, physics, d0, end time, partial). `run`
    re-plans before it starts the points, and a rewritten scene would restart a failed run with other
    settings, or leave a completed run's results under a scene they did not come from."""
    for p in pts:
        path = os.path.join(study, p["name"], "point.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            old = json.load(f)
        changed = [k for k in STORE_KEYS if old.get(k) != p.get(k)]
        if changed:
            what = ", ".join("physics" if k == "physics" else f"{k} {old.get(k)!r} -> {p.get(k)!r}" for k in changed)
            raise SystemExit(f"{path}: this plan would change the point ({what}). Give the settings the study "
                             f"was planned with, or remove {os.path.dirname(path)} to plan the point anew")


def settle_study_settings(args):
    """Fills every setting of STUDY_SETTINGS that the command line left out (None) from the study folder,
    else the default; refuses one given with another value than the folder's (one folder per setting)."""
    study = os.path.abspath(args.study)
    on_disk = study_settings_on_disk(study)
    source = os.path.join(study, STUDY_FILE) if os.path.exists(os.path.join(study, STUDY_FILE)) \
        else os.path.join(study, "*/point.json")
    for key, default in STUDY_SETTINGS.items():
        given = getattr(args, key, None)
        if key in on_disk:
            held = on_disk[key]
            same = sorted(given) == sorted(held) if key == "partial_h" and given is not None else given == held
            if given is not None and not same:
                flag = "--" + key.replace("_", "-")
                raise SystemExit(f"{source}: the study was planned with {key} = {held!r}; this command asks for "
                                 f"{flag} {given!r}. A study folder keeps its settings: leave {flag} out, "
                                 f"or use another --study folder")
            setattr(args, key, held)
        else:
            setattr(args, key, default if given is None else given)


def plan(args):
    study = os.path.abspath(args.study)
    os.makedirs(study, exist_ok=True)
    pts = points(args)   # --only checked before anything is written
    refuse_replanned_points(study, pts)
    settings = {k: getattr(args, k, v) for k, v in STUDY_SETTINGS.items()}
    write_if_changed(os.path.join(study, STUDY_FILE), json.dumps(settings, indent=1) + "\n")
    flume = os.path.abspath(args.flume)
    cmds = []
    tops = {}   # H/d0 -> the top layer file of the base at that resolution, written once
    for p in pts:
        d = os.path.join(study, p["name"])
        os.makedirs(d, exist_ok=True)
        h = p["h_over_d0"]
        if h not in tops:
            tops[h] = write_layers(study, args.base, h, args.snapshot_interval)
        top = tops[h]
        keys = option_keys(p.get("option"))
        if p["end_time_s"] != lnec_scene.END_TIME_S:
            keys["end_time_s"] = p["end_time_s"]
        write_if_changed(os.path.join(d, "scene.yaml"),
                         fragment_text(os.path.relpath(top, d), keys, f"point {p['name']} of base {args.base}"))
        with open(os.path.join(d, "point.json"), "w") as f:
            json.dump(p, f, indent=1)
        cmds.append((p["name"], point_command(study, p, flume, args.threads)))
    with open(os.path.join(study, "commands.txt"), "w") as f:
        for _, c in cmds:
            f.write(c + "\n")
    with open(os.path.join(study, "points.txt"), "w") as f:
        for n, _ in cmds:
            f.write(n + "\n")
    with open(os.path.join(study, "slurm_array.sh"), "w") as f:
        f.write("#!/bin/bash\n")
        f.write("# One array task per study point; line N of commands.txt is task N (points.txt names them).\n")
        f.write("# Submit: sbatch slurm_array.sh   (then: scripts/accuracy_cost.py collect --study DIR)\n")
        f.write(f"#SBATCH --job-name=lnec_accuracy_cost\n#SBATCH --array=1-{len(cmds)}\n")
        f.write(f"#SBATCH --cpus-per-task={max(1, args.threads)}\n#SBATCH --time={args.slurm_time}\n")
        f.write(f"#SBATCH --output={study}/slurm_%A_%a.out\n")
        f.write(f'sed -n "${{SLURM_ARRAY_TASK_ID}}p" {shlex.quote(os.path.join(study, "commands.txt"))} | bash\n')
    os.chmod(os.path.join(study, "slurm_array.sh"), 0o755)
    return cmds


def run(args):
    cmds = plan(args)   # --only already applied (points)
    pending = list(cmds)
    active = []

    def stop_all(signum, _frame):
        # Each point runs in its own session (so a probe can stop its whole shell line); pass the stop
        # on, so every flume writes its checkpoint and the next `run` resumes it.
        for name, proc, _ in active:
            os.killpg(proc.pid, signal.SIGTERM)
        for name, proc, _ in active:
            proc.wait()
            print(f"stopped {name} (signal {signum}); `run` again resumes it from its checkpoint", flush=True)
        sys.exit(128 + signum)

    signal.signal(signal.SIGTERM, stop_all)
    signal.signal(signal.SIGINT, stop_all)
    while pending or active:
        while pending and len(active) < args.jobs:
            name, c = pending.pop(0)
            print(f"start {name}", flush=True)
            active.append((name, subprocess.Popen(c, shell=True, start_new_session=True), time.time()))
        time.sleep(2)
        for item in list(active):
            name, proc, started = item
            if proc.poll() is not None:
                print(f"done  {name} (rc {proc.returncode})", flush=True)
                active.remove(item)
            elif args.max_wall and time.time() - started > args.max_wall:
                # A throughput probe: stop the point; collect extrapolates from its last progress line.
                os.killpg(proc.pid, signal.SIGTERM)
                proc.wait()
                print(f"stopped {name} after {args.max_wall:.0f} s (throughput probe)", flush=True)
                active.remove(item)


def parse_duration_s(s):
    total = 0.0
    for v, u in re.findall(r"([0-9.]+)([hms])", s):
        total += float(v) * {"h": 3600, "m": 60, "s": 1}[u]
    return total


def progress_lines(log_path):
    """The (t_s, steps, wall_s, segment) of every progress line of a point's log.

    A resumed run appends to the log and its progress lines count wall time from the resume: a line
    whose wall time falls below the one before starts a new segment, and wall_s adds up the segments
    before it (each to its last progress line, so up to one progress interval per stop is missed)."""
    out = []
    offset, last, segment = 0.0, 0.0, 0
    if os.path.exists(log_path):
        with open(log_path) as f:
            for line in f:
                m = PROGRESS_RE.search(line)
                if m:
                    wall = parse_duration_s(m.group(4))
                    if wall < last:
                        offset += last
                        segment += 1
                    last = wall
                    out.append({"t_s": float(m.group(1)), "steps": int(m.group(3)),
                                "wall_s": offset + wall, "segment": segment})
    return out


def last_progress(log_path):
    lines = progress_lines(log_path)
    return lines[-1] if lines else None


def early_dt_ratio(study):
    """dt early in the run / mean dt of the whole run, from the completed full run with the most steps:
    the step shrinks once waves break, so an extrapolation from the first seconds is scaled by this."""
    best = None
    for name in os.listdir(study):
        man = os.path.join(study, name, "run", "manifest.json")
        pj = os.path.join(study, name, "point.json")
        if not (os.path.exists(man) and os.path.exists(pj)):
            continue
        m = json.load(open(man))
        if m.get("status") != "completed" or json.load(open(pj)).get("partial"):
            continue
        lines = progress_lines(os.path.join(study, name, "log.txt"))
        if not lines or not m.get("mean_dt_s"):
            continue
        early = lines[0]["t_s"] / max(1, lines[0]["steps"])
        if best is None or m["steps"] > best[1]:
            best = (early / m["mean_dt_s"], m["steps"], name)
    return best


def collect_point(study, p):
    d = os.path.join(study, p["name"])
    run_dir = os.path.join(d, "run")
    r = dict(p)
    r.update({"status": "not started", "extrapolated": False})
    man_path = os.path.join(run_dir, "manifest.json")
    if not os.path.exists(man_path):
        return r
    with open(man_path) as f:
        m = json.load(f)
    r["status"] = m.get("status")
    r["particles"] = m.get("particles")
    r["threads"] = m.get("threads")
    if m.get("machine"):
        # Where the run ran (flume writes it into the manifest), not where it is collected.
        mm = m["machine"]
        r["machine"] = f"{mm.get('cpu', '?')} with {mm.get('simd_lanes', '?')} lanes, {mm.get('logical_cores', '?')} cores"
    full_t = lnec_scene.END_TIME_S
    if m.get("status") == "completed":
        r.update({"steps": m.get("steps"), "mean_dt_s": m.get("mean_dt_s"), "wall_time_s": m.get("wall_s"),
                  "simulated_time_s": m.get("simulated_s")})
        if p["partial"]:
            r["extrapolated"] = True
            r["full_wall_time_s"] = m["wall_s"] * full_t / m["simulated_s"]
        else:
            r["full_wall_time_s"] = m["wall_s"]
            a = lnec_analyse.analyse(run_dir, plots=False)
            r["overtopping"] = a["overtopping"]
            r["wave_heights"] = a["wave_heights"]
            r["final_volume_m3_per_m"] = a["final_volume_m3_per_m"]
    else:
        lines = progress_lines(os.path.join(d, "log.txt"))
        if lines and lines[-1]["t_s"] > 0:
            pr = lines[-1]
            # Rate between the first and last progress lines (leaves out the set-up), scaled by the
            # early/mean dt ratio of a completed run (the step shrinks once waves break).
            # A resumed run's rate comes from its last segment (the one still running or last stopped).
            seg = [x for x in lines if x["segment"] == pr["segment"]]
            if len(seg) >= 2 and seg[-1]["t_s"] > seg[0]["t_s"]:
                rate = (seg[-1]["t_s"] - seg[0]["t_s"]) / (seg[-1]["wall_s"] - seg[0]["wall_s"])
            else:
                rate = pr["t_s"] / pr["wall_s"]
            ratio = early_dt_ratio(study)
            corr = ratio[0] if ratio else 1.0
            r.update({"steps": pr["steps"], "simulated_time_s": pr["t_s"], "wall_time_s": pr["wall_s"],
                      "mean_dt_s": pr["t_s"] / max(1, pr["steps"]), "extrapolated": True,
                      "dt_correction": corr,
                      "full_wall_time_s": (full_t - pr["t_s"]) / rate * corr + pr["wall_s"]})
        if not p["partial"] and os.path.exists(os.path.join(run_dir, "probes.csv")):
            # Overtopping so far (up to the last probe row), labelled as incomplete in the table.
            a = lnec_analyse.analyse(run_dir, plots=False)
            r["overtopping_so_far"] = a["overtopping"]
            r["probe_time_s"] = a["simulated_time_s"]
            r["volume_so_far_m3_per_m"] = a["final_volume_m3_per_m"]
    return r


def gauge_series(study, name):
    s = lnec_analyse.read_probes(os.path.join(study, name, "run"))
    return s


def height_errors(study, results):
    """Wave heights at G1-G3 against the finest completed full run and against Stokes 2nd order."""
    full = [r for r in results if r["kind"] == "resolution" and not r["partial"] and r["status"] == "completed"]
    finest = max(full, key=lambda r: r["h_over_d0"]) if full else None
    th = lnec_scene.WAVE_HEIGHT_M
    for r in results:
        if "wave_heights" not in r:
            # A stored entry that kept only its height errors: the one against the finest run keeps
            # the name of the run it was measured against (r["finest"]), which the page shows when a
            # finer run has completed since.
            if finest is None or r.get("finest") is None or r["name"] == finest["name"]:
                r["height_error_vs_finest"] = float("nan")
            continue
        e_th, e_fine = [], []
        for g in ("G1", "G2", "G3"):
            h = r["wave_heights"][g]["mean_height_m"]
            e_th.append((h - th) / th)
            # A stored finest run may have kept only its height errors (no per-gauge heights).
            if finest and finest is not r and "wave_heights" in finest:
                hf = finest["wave_heights"][g]["mean_height_m"]
                e_fine.append((h - hf) / hf)
        r["height_error_vs_theory"] = float(np.nanmean(np.abs(e_th)))
        r["height_error_vs_finest"] = float(np.nanmean(np.abs(e_fine))) if e_fine else float("nan")
        r["finest"] = finest["name"] if finest else None
    return finest


def fmt_time(s):
    if s is None or not np.isfinite(s):
        return "-"
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.1f} min"
    return f"{s / 3600:.1f} h"


def plots(results, img_dir, prefix="lnec"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(img_dir, exist_ok=True)
    out = {}
    # Pareto: |error after W6| vs wall time.
    done = [r for r in results if "overtopping" in r and np.isfinite(r["overtopping"][5]["error_vs_experiment"])]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r in done:
        x, y = r["wall_time_s"], abs(r["overtopping"][5]["error_vs_experiment"]) * 100
        ax.plot(x, y, "o" if r["kind"] == "resolution" else "s", color="C0" if r["kind"] == "resolution" else "C1")
        ax.annotate(r["name"], (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    pts = sorted((r["wall_time_s"], abs(r["overtopping"][5]["error_vs_experiment"]) * 100) for r in done)
    front, best = [], float("inf")
    for x, y in pts:
        if y < best:
            front.append((x, y)); best = y
    if front:
        ax.step([f[0] for f in front], [f[1] for f in front], where="post", color="k", lw=0.8, label="Pareto front")
    ax.axhline(15, color="C3", ls="--", lw=0.8, label="15 % target")
    ax.plot(SEED_WALL_H * 3600, 7.8, "k*", ms=10, label="seed study, H/d0 = 60 (204 h, one i7 930 core)")
    ax.set_xscale("log"); ax.set_xlabel("wall time [s] (this machine; the seed point on its own)"); ax.set_ylabel("|cumulative overtopping error after W6| [%]")
    ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
    fig.tight_layout(); p = os.path.join(img_dir, f"{prefix}_pareto.png"); fig.savefig(p, dpi=110); plt.close(fig); out["pareto"] = p
    # Cost vs resolution (none when no resolution point has a cost: `collect --only` of options alone).
    res = [r for r in results if r["kind"] == "resolution" and r.get("full_wall_time_s")]
    out["cost"] = out["fit"] = None
    if res:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        meas = [r for r in res if not r["extrapolated"]]
        extr = [r for r in res if r["extrapolated"]]
        ax.plot([r["h_over_d0"] for r in meas], [r["full_wall_time_s"] for r in meas], "o", label="measured (full 12 s)")
        ax.plot([r["h_over_d0"] for r in extr], [r["full_wall_time_s"] for r in extr], "^", mfc="none",
                label="extrapolated from a partial run's throughput")
        fit = None
        if len(res) >= 2:
            x = np.log([r["h_over_d0"] for r in res]); y = np.log([r["full_wall_time_s"] for r in res])
            pexp, c = np.polyfit(x, y, 1)
            fit = {"exponent": float(pexp), "prefactor_s": float(math.exp(c)), "points": len(res)}
            xx = np.linspace(min(x), max(x), 50)
            ax.plot(np.exp(xx), np.exp(c + pexp * xx), "k--", lw=0.8, label=f"fit: wall ~ (H/d0)^{pexp:.2f}")
        ax.set_xscale("log"); ax.set_yscale("log"); ax.set_xlabel("H/d0"); ax.set_ylabel("wall time for 12 s [s]")
        ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
        fig.tight_layout(); p = os.path.join(img_dir, f"{prefix}_cost_vs_resolution.png"); fig.savefig(p, dpi=110); plt.close(fig)
        out["cost"] = p; out["fit"] = fit
    # Options.
    opts = [r for r in results if r["kind"] == "option" or (r["kind"] == "resolution" and "overtopping" in r
                                                           and r["h_over_d0"] == (results[-1]["h_over_d0"]))]
    opts = [r for r in opts if r.get("full_wall_time_s")]
    if opts:
        fig, axs = plt.subplots(1, 2, figsize=(11, 4))
        names = [r["name"] for r in opts]
        err = [r["overtopping"][5]["error_vs_experiment"] * 100 if "overtopping" in r else np.nan for r in opts]
        axs[0].bar(names, np.nan_to_num(err), color=["C0" if r["kind"] == "resolution" else "C1" for r in opts])
        for i, e in enumerate(err):
            if not np.isfinite(e):
                axs[0].text(i, -5, "unfinished", rotation=90, ha="center", va="top", fontsize=7)
        axs[0].axhline(15, color="C3", ls="--", lw=0.8); axs[0].axhline(-15, color="C3", ls="--", lw=0.8)
        axs[0].set_ylabel("overtopping error after W6 [%]")
        axs[1].bar(names, [r["full_wall_time_s"] for r in opts],
                   color=["0.6" if r["extrapolated"] else "C0" for r in opts])
        axs[1].set_ylabel("wall time for 12 s [s] (grey: extrapolated)")
        for a in axs:
            a.tick_params(axis="x", rotation=60, labelsize=7); a.grid(alpha=0.3, axis="y")
        fig.tight_layout(); p = os.path.join(img_dir, f"{prefix}_options.png"); fig.savefig(p, dpi=110); plt.close(fig)
        out["options"] = p
    return out


def machine_line(load=True):
    cpu, flags = "unknown CPU", ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name") and cpu == "unknown CPU":
                    cpu = line.split(":", 1)[1].strip()
                if line.startswith("flags"):
                    flags = " " + line.split(":", 1)[1].strip() + " "
                    break
    except OSError:
        pass
    # The vector width matters as much as the name: "AMD EPYC" VMs came with and without AVX-512.
    tokens = set(flags.split())
    # The feature set the SPH loops need for their eight-lane form (sph/core/rate_evaluation.cpp).
    avx512 = {"avx512f", "avx512dq", "avx512vl", "avx512bw", "avx512cd"} <= tokens
    isa = "AVX-512" if avx512 else "AVX2" if "avx2" in tokens else "no AVX2"
    line = f"{cpu} with {isa} lanes, {os.cpu_count()} cores"   # the form flume's manifest gives
    return line + f" (load average {os.getloadavg()[0]:.1f} at collection)" if load else line


# The result store: every point's collected result, kept beside the generated page so that points run
# in different sessions, on different machines or as a cluster's array tasks add up to one table. A
# point the study folder does not hold (not started there) is taken from the store when the store's
# entry ran the same physics, d0 and end time; so is a completed stored point whose rerun in the study
# has not finished. The study folder's result wins otherwise.
STORE_KEYS = ("base", "physics", "d0_m", "end_time_s", "partial")
# Numbers a stored entry may hold as null (strict JSON has no NaN): read back as NaN.
STORE_NUMBERS = ("height_error_vs_finest", "height_error_vs_theory", "wave_end_s", "error_vs_experiment",
                 "error_vs_seed_sph", "simulated_m3_per_m", "mean_height_m", "full_wall_time_s",
                 "volume_so_far_m3_per_m", "final_volume_m3_per_m")


def store_path(args):
    if args.store:
        return None if args.store == "none" else os.path.abspath(args.store)
    if not args.doc:
        return None
    return os.path.join(os.path.dirname(os.path.abspath(args.doc)), f"accuracy_cost_{args.base}_results.json")


def _nan_to_null(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _nan_to_null(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_nan_to_null(x) for x in v]
    return v


def _null_to_nan(v, key=None):
    if v is None and key in STORE_NUMBERS:
        return float("nan")
    if isinstance(v, dict):
        return {k: _null_to_nan(x, k) for k, x in v.items()}
    if isinstance(v, list):
        return [_null_to_nan(x, key) for x in v]
    return v


def load_store(path):
    """The stored entries, a list (one point name may appear with different physics, d0 or end time)."""
    if not path or not os.path.exists(path):
        return []
    with open(path) as f:
        data = json.load(f)
    return [_null_to_nan(r) for r in data.get("points", [])]


def same_point(a, b):
    return a.get("name") == b.get("name") and all(
        json.dumps(a.get(k), sort_keys=True) == json.dumps(b.get(k), sort_keys=True) for k in STORE_KEYS)


def stored_match(stored, r):
    return next((s for s in stored if same_point(s, r)), None)


def merge_with_store(results, stored, study=None):
    """The study's results with stored entries in place of those it does not hold: a point not started
    here, an unfinished point where the store has it completed, and an unfinished point where the store
    has it from another study (a throughput probe measured elsewhere is not replaced by this study's
    run in progress, whose extrapolation comes from a machine that may be shared)."""
    out = []
    for r in results:
        s = stored_match(stored, r)
        unfinished = r["status"] != "completed"
        use = s is not None and (
            r["status"] == "not started" or (unfinished and s.get("status") == "completed")
            or (unfinished and study is not None and s.get("study") not in (None, study)))
        out.append({**s, "from_store": True} if use else r)
    return out


def save_store(path, results, stored, study, machine):
    """Writes the stored entries with this collection's results in place of their own earlier entry
    (same name, physics, d0 and end time); entries of other points, or of the same name with other
    physics, are kept. An unchanged result keeps the date it was first collected."""
    today = time.strftime("%Y-%m-%d")
    keep = [dict(s) for s in stored]
    for r in results:
        if r["status"] == "not started" or r.get("from_store"):
            continue
        entry = {**r, "collected": today, "study": study, "machine": r.get("machine", machine)}
        old = stored_match(keep, r)
        if old is not None:
            same = all(json.dumps(_nan_to_null(old.get(k)), sort_keys=True) == json.dumps(_nan_to_null(r.get(k)), sort_keys=True)
                       for k in r)
            if same:
                entry["collected"] = old.get("collected", today)
            keep[keep.index(old)] = entry
        else:
            keep.append(entry)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"about": "scripts/accuracy_cost.py collect: one entry per point (name, physics, d0, end time), "
                            "the last collected result",
                   "points": _nan_to_null(sorted(keep, key=lambda r: (r["name"], r.get("d0_m", 0))))},
                  f, indent=1, allow_nan=False)
    os.replace(tmp, path)


def collect(args):
    study = os.path.abspath(args.study)
    pts = points(args)
    store = store_path(args)
    stored = load_store(store)
    results = merge_with_store([collect_point(study, p) for p in pts], stored, study)
    finest = height_errors(study, results)
    if store:
        save_store(store, results, stored, study, machine_line(load=False))
    with open(os.path.join(study, "results.json"), "w") as f:
        json.dump(results, f, indent=1, default=float)
    cols = ["name", "h_over_d0", "status", "particles", "steps", "mean_dt_s", "wall_time_s", "full_wall_time_s",
            "extrapolated"] + [f"err_W{k}" for k in range(1, 7)] + ["height_error_vs_finest", "height_error_vs_theory"]
    with open(os.path.join(study, "results.csv"), "w") as f:
        w = csv.writer(f); w.writerow(cols)
        for r in results:
            row = [r.get(c, "") for c in cols[:9]]
            row += [r["overtopping"][k]["error_vs_experiment"] if "overtopping" in r else "" for k in range(6)]
            row += [r.get("height_error_vs_finest", ""), r.get("height_error_vs_theory", "")]
            w.writerow(row)
    # The seed base keeps the historic image names; another base gets its own.
    prefix = "lnec" if args.base == "seed" else f"lnec_{args.base}"
    # The figures go to img/ beside the page, as the page links them.
    figs = plots(results, os.path.join(os.path.dirname(os.path.abspath(args.doc)), "img"), prefix) if args.doc else {}
    if args.doc:
        write_doc(args.doc, results, finest, figs, study, store)
    for r in results:
        e6 = f"{100 * r['overtopping'][5]['error_vs_experiment']:+.1f}%" if "overtopping" in r else "-"
        print(f"{r['name']:18s} {r['status']:12s} N={r.get('particles', '-')!s:7s} wall {fmt_time(r.get('wall_time_s'))}"
              f" full {fmt_time(r.get('full_wall_time_s'))}{' (extrap.)' if r['extrapolated'] else ''}  W6 {e6}")


def within_target(r):
    return "overtopping" in r and all(abs(r["overtopping"][k]["error_vs_experiment"]) <= 0.15 for k in range(1, 6))


def w2_w6(r):
    """The cumulative overtopping errors after W2-W6 in percent, as "+1.1 / -8.5 / ..."."""
    return " / ".join(f"{100 * r['overtopping'][k]['error_vs_experiment']:+.1f}" for k in range(1, 6))


def other_bases_cheapest(store, base):
    """(base, cheapest completed point within 15 % or None, the completed points) for every other base's
    store beside this one."""
    if not store:
        return []
    out = []
    for b in sorted(BASES):
        path = os.path.join(os.path.dirname(store), f"accuracy_cost_{b}_results.json")
        if b == base or not os.path.exists(path):
            continue
        done = [r for r in load_store(path) if r.get("status") == "completed"]
        ok = [r for r in done if within_target(r)]
        out.append((b, min(ok, key=lambda r: r["wall_time_s"]) if ok else None, done))
    return out


def write_doc(path, results, finest, figs, study, store=None):
    L = []
    L.append("# What accuracy costs: the LNEC breakwater at several resolutions and physics options\n")
    L.append("Generated by `scripts/accuracy_cost.py collect --study STUDY --doc docs/accuracy_cost.md` from the runs "
             f"in the study folder and the result store `{os.path.basename(store) if store else '(none)'}` beside this "
             "page (points run in other study folders or on other machines; marked `stored` with the date they were "
             "collected); "
             "the case is `cases/lnec_breakwater` (docs/lnec_breakwater.md). Re-run the command after more points "
             "finish and this page and the store are rewritten.\n")
    # Where each point ran: the stored points name their machine and date, the study's ran here.
    where, here = {}, machine_line(load=False)
    for r in results:
        if r["status"] == "not started":
            continue
        key = (f"{r.get('machine', '?')}, collected {r.get('collected', '?')}" if r.get("from_store")
               else f"{r.get('machine', here)}, this collection")
        where[key] = where.get(key, 0) + 1
    L.append("**Machines:** " + "; ".join(f"{k} ({n} point{'s' if n > 1 else ''})" for k, n in where.items())
             + ". Each point ran as its own `flume run` process on "
             f"{'/'.join(sorted({str(r['threads']) for r in results if r.get('threads')})) or '-'} thread(s); points "
             "that ran side by side share the machine's memory bandwidth, so wall times carry that noise.\n")
    base = results[0].get("base", "seed")
    desc = BASES[base]["about"] if base in BASES else "?"
    L.append(f"**Physics** of the resolution points (`--base {base}`): {desc} "
             "(scripts/accuracy_study.yaml); each option changes one section of it "
             "(`flume check STUDY/POINT/scene.yaml --resolved` prints a point's complete scene, and "
             "STUDY/POINT/run/scene.yaml is the one it ran).\n")
    if base != "seed":
        L.append("The seed physics' own study (`--base seed`: the seed's repulsive walls without corrections, "
                 "which leak particles through the breakwater face at H/d0 = 10 and overtop 70-95 % too little) "
                 "and the single option runs are in docs/lnec_breakwater.md.\n")
    L.append("**Errors.** `err Wn`: cumulative overtopping after wave n against the experiment (Table 2 of the "
             "study; waves separated as in `scripts/lnec_analyse.py`). `dH fine`: mean |relative difference| of the "
             "mean zero-up-crossing wave height at G1-G3 from the finest completed full run "
             f"({finest['name'] if finest else 'none'}; a stored point that kept only this error, not its heights, "
             "shows it against the run that was finest when it was collected, named in brackets), `dH th`: the same against H = 0.14 m (Stokes 2nd order keeps "
             "the crest-to-trough height H; the crest and trough asymmetry is in the gauge plot), in the window from "
             "the front's arrival at the group velocity plus the ramp, for two periods (at G2-G3 the structure's "
             "reflection already overlaps: no reflection-free window exists there).\n")
    L.append("**Extrapolated costs** (marked so): a point that did not run its 12 s (the H/d0 = 60 throughput "
             "probe, points stopped after `--max-wall` seconds, points unfinished at collection) gets "
             "wall_so_far + (12 s - t_so_far) / rate * c, with the rate in simulated seconds per wall second between "
             "its first and last progress lines (set-up left out) and c = (dt early in the run)/(mean dt over 12 s) "
             "of the completed full run with the most steps (the step shrinks once the waves break). Such a rate "
             "comes from a minute or so of a loaded machine: take it to +-30 %.\n")
    L.append("| point | H/d0 | status | particles | steps | mean dt [s] | wall | wall for 12 s | err W1 | W2 | W3 | W4 | W5 | W6 | dH fine | dH th |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        if r["status"] == "not started":
            if r["kind"] == "option":
                continue  # options not run are left out; the resolution points not run are listed
            L.append(f"| {r['name']} | {r['h_over_d0']} | not run | - | - | - | - | - | - | - | - | - | - | - | - | - |")
            continue
        errs = [f"{100 * r['overtopping'][k]['error_vs_experiment']:+.0f}%" if "overtopping" in r else "-" for k in range(6)]
        if "overtopping_so_far" in r:
            # Unfinished: only waves whose end lies before the record's end (not the last, open event).
            for k, row in enumerate(r["overtopping_so_far"]):
                if np.isfinite(row["wave_end_s"]) and row["wave_end_s"] < r["probe_time_s"] - 1e-9:
                    errs[k] = f"{100 * row['error_vs_experiment']:+.0f}%*"
        mdt = f"{r['mean_dt_s']:.2e}" if r.get("mean_dt_s") else "-"
        full = fmt_time(r.get("full_wall_time_s")) + (" (extrapolated)" if r["extrapolated"] else "")
        if (r.get("threads") or 1) > 1:
            full += f" ({r['threads']} threads)"
        dhf = f"{100 * r['height_error_vs_finest']:.1f}%" if np.isfinite(r.get("height_error_vs_finest", np.nan)) else "-"
        if dhf != "-" and finest and r.get("finest") != finest["name"]:
            dhf += f" (vs {r['finest']})"
        dht = f"{100 * r['height_error_vs_theory']:.1f}%" if np.isfinite(r.get("height_error_vs_theory", np.nan)) else "-"
        status = r["status"] if r["status"] != "running" else "unfinished"
        if r["partial"]:
            status += " (partial by design)"
        if r.get("from_store"):
            status += f" (stored, collected {r.get('collected', '?')})"
        if r.get("simulated_time_s") is not None and r["status"] != "completed":
            status += f", t = {r['simulated_time_s']:.3g} s"
        if "overtopping_so_far" in r and np.isfinite(r["volume_so_far_m3_per_m"]):
            status += f", tank {r['volume_so_far_m3_per_m']:.4f} m3/m so far"
        L.append(f"| {r['name']} | {r['h_over_d0']} | {status} | {r.get('particles', '-')} | {r.get('steps', '-')} | {mdt} | "
                 f"{fmt_time(r.get('wall_time_s'))} | {full} | " + " | ".join(errs) + f" | {dhf} | {dht} |")
    L.append("")
    L.append("`*`: from an unfinished run, a wave that ended before the run was stopped.\n")
    fit = figs.get("fit")
    if fit:
        multi = [f"{r['name']} ({r['threads']} threads)" for r in results
                 if r["kind"] == "resolution" and r.get("full_wall_time_s") and (r.get("threads") or 1) > 1]
        note = (f" Not all points ran on one thread: {', '.join(multi)}; their wall time is fitted as measured, so "
                "the exponent is lower than one thread would give." if multi else "")
        L.append(f"**Cost against resolution:** wall ~ (H/d0)^{fit['exponent']:.2f} over {fit['points']} points "
                 "(measured and extrapolated together; N ~ (H/d0)^2 particles times steps ~ H/d0 gives 3 in theory)."
                 f"{note}\n")
    L.append(f"![Pareto](img/{os.path.basename(figs['pareto'])})\n")
    if figs.get("cost"):
        L.append(f"![cost](img/{os.path.basename(figs['cost'])})\n")
    if "options" in figs:
        L.append(f"![options](img/{os.path.basename(figs['options'])})\n")
    if finest and "overtopping" in finest:
        e6 = finest["overtopping"][5]["error_vs_experiment"]
        L.append(f"**The finest full run, {finest['name']} (H/d0 = {finest['h_over_d0']}):** cumulative overtopping "
                 f"after W6 {100 * e6:+.1f} % of the experiment, W2-W6 {w2_w6(finest)} %: "
                 + ("within 15 % after each of W2-W6, W6 included (the target: met)." if within_target(finest)
                    else "not within 15 % on all of W2-W6 (the target: not met).")
                 + " The study's own SPH run was 8 % low after W6.\n")
    ok = [r for r in results if within_target(r)]
    if ok:
        best = min(ok, key=lambda r: r["wall_time_s"])
        L.append(f"**Cheapest configuration within 15 % (W2-W6 cumulative):** {best['name']}, "
                 f"{fmt_time(best['wall_time_s'])}, a speed-up of {SEED_WALL_H * 3600 / best['wall_time_s']:.0f}x over the "
                 "study's 204 h (different CPU and thread count).\n")
    else:
        L.append("**No point run so far stays within 15 % on W2-W6**; see the table for the measured errors.\n")
    others = other_bases_cheapest(store, base)
    if others:
        L.append("**The other bases' stores beside this page** (their own pages: `collect --base B --doc PAGE`), the "
                 "cheapest point within 15 % of each:\n")
        for b, r, done in others:
            if r:
                L.append(f"- `--base {b}`: {r['name']} ({r['particles']} particles), {fmt_time(r['wall_time_s'])} on "
                         f"{r.get('threads', '?')} thread(s) of {r.get('machine', '?')} (collected "
                         f"{r.get('collected', '?')}), W2-W6 {w2_w6(r)} %, a speed-up of "
                         f"{SEED_WALL_H * 3600 / r['wall_time_s']:.0f}x")
            else:
                L.append(f"- `--base {b}`: no stored point within 15 % (completed: "
                         + ", ".join(f"{d['name']} W2-W6 {w2_w6(d)} %" for d in done) + ")")
        L.append("")
    L.append(f"Study folder at collection: `{os.path.basename(os.path.normpath(study))}` (STUDY); `commands.txt` and "
             "`slurm_array.sh` there hold the same command "
             "per point (a stored point names the folder it ran in, `study` in the store). A point's command skips a "
             "completed run, resumes a stopped one from its checkpoint (`flume run --resume`; `run` passes SIGINT/SIGTERM "
             "on so every point writes one) and starts a failed one afresh, so a multi-hour point can span interrupted "
             "runs or Slurm time limits.\n")
    with open(path, "w") as f:
        f.write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=["plan", "run", "collect"])
    ap.add_argument("--study", required=True, help="study folder")
    ap.add_argument("--jobs", type=int, default=1, help="points run at once")
    ap.add_argument("--threads", type=int, default=1, help="threads per point (1 is fastest on a loaded 2-core machine)")
    ap.add_argument("--max-wall", type=float, default=0.0,
                    help="stop each point after this many wall seconds (throughput probe; 0: no limit)")
    ap.add_argument("--only", nargs="*", help="plan, run or collect only these points")
    ap.add_argument("--end-time", type=float,
                    help="simulated seconds of the full points (default: the case's 12 s; shorter for a smoke "
                         "test of the study's machinery, e.g. the Slurm test)")
    ap.add_argument("--options-h", type=int, help="H/d0 of the options sweep (default 10)")
    ap.add_argument("--base", choices=sorted(BASES),
                    help="physics of the resolution points and base of the options (default seed: the study's "
                         "own; one study folder per base)")
    ap.add_argument("--partial-time", type=float, help="simulated seconds of the partial points (default 0.1)")
    ap.add_argument("--partial-h", type=int, nargs="*",
                    help="the H/d0 of the resolution points run for --partial-time only (default: 60; "
                         "none given: every resolution point runs the full time, e.g. the seed case in full)")
    ap.add_argument("--snapshot-interval", type=float, help="snapshot interval of the scenes [s] (default 0.5)")
    ap.add_argument("--flume", default=default_flume(),
                    help="the flume the points run (default: the build tree's, else the one on PATH)")
    ap.add_argument("--slurm-time", default="48:00:00")
    ap.add_argument("--doc", help="write this Markdown page (collect)")
    ap.add_argument("--store", help="result store read and updated by collect (default with --doc: "
                                    "accuracy_cost_<base>_results.json beside the page; 'none': no store)")
    a = ap.parse_args()
    settle_study_settings(a)
    {"plan": plan, "run": run, "collect": collect}[a.action](a)


if __name__ == "__main__":
    main()
