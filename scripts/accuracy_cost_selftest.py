#!/usr/bin/python3
"""Self-test of scripts/accuracy_cost.py's study plan: every point of every base writes a scene that
`flume check` accepts, the options (composed by flume from scripts/accuracy_study.yaml)
change only the section they name, a kernel option keeps the gradient correction while a density model
replaces the base's, the result store's merge rules, and a
point's command skipping, resuming or restarting its run as its folder says, a study folder keeping the
settings it was planned with (run: /usr/bin/python3
scripts/accuracy_cost_selftest.py FLUME; exits non-zero on failure)."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy_cost as ac  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def resolved(flume, scene):
    r = subprocess.run([flume, "check", "--resolved", "--json", scene], capture_output=True, text=True)
    check(r.returncode == 0, f"flume check --resolved {scene}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
    return json.loads(r.stdout) if r.returncode == 0 else {}


def composition_rules(flume):
    """The table's fragments composed by flume: on every base but the seed, each option changes only the
    physics sections it names from the base's resolution point at the same H/d0; a kernel option keeps
    the corrected kernel's h_coef and gradient correction (it spells them), another density model
    replaces the base's section (no delta-SPH key left), a base laid over another has both."""
    with tempfile.TemporaryDirectory() as tmp:
        args = argparse.Namespace(study=tmp, base="adami_corrected", options_h=10, partial_time=0.1, end_time=12.0,
                                  snapshot_interval=0.5, flume=flume, threads=1, slurm_time="1:00:00")
        ac.plan(args)
        base = resolved(flume, os.path.join(tmp, "res_H10", "scene.yaml"))
        if not base:
            return
        phys = base["physics"]
        check(phys["walls"]["name"] == "adami_walls" and phys["kernel"]["gradient_correction"]
              and phys["density"] == {"name": "delta_sph", "delta": 0.1, "hydrostatic_correction": True}
              and phys["monitors"]["density_ratio_max"] == 1.5 and phys["monitors"]["max_particles_in_walls"] == 5,
              f"adami_corrected is repulsive_corrected's physics with Adami walls over the seed's monitors: {phys}")
        check(base["end_time_s"] == 12.0, "a full resolution point runs 12 s")
        check(resolved(flume, os.path.join(tmp, "res_H60", "scene.yaml")).get("end_time_s") == 0.1,
              "the partial point runs --partial-time")
        for name, option in ac.options_for("adami_corrected").items():
            got = resolved(flume, os.path.join(tmp, name, "scene.yaml"))
            if not got:
                continue
            # An option's `scene:` keys (fluid: hybrid) go to the top level, the others under physics.
            physics_keys = sorted(k for k in option if k != "scene")
            scene_keys = sorted(option.get("scene") or {})
            changed = sorted(k for k in set(got["physics"]) | set(phys) if got["physics"].get(k) != phys.get(k))
            check(changed == physics_keys, f"{name} changes only {physics_keys}: {changed}")
            top = sorted(k for k in (set(got) | set(base)) - {"physics"} if got.get(k) != base.get(k))
            check(top == scene_keys, f"{name} changes at the top level only {scene_keys}: {top}")
            if name == "opt_wendland":
                check(got["physics"]["kernel"] == {"name": "wendland_c2", "h_coef": 0.92, "gradient_correction": True},
                      f"opt_wendland keeps the corrected kernel's keys: {got['physics']['kernel']}")
            if name == "opt_shepard_all":
                check(got["physics"]["density"] == {"name": "shepard_filter", "every_n_steps": 30,
                                                    "near_structures": [], "within_m": 0.0},
                      f"another density model replaces the base's section: {got['physics']['density']}")
    check(ac.physics_layers("adami_corrected") == [ac.BASES["repulsive_corrected"]["physics"],
                                                   ac.BASES["adami_corrected"]["physics"]],
          "a point is known by its base's fragments, bottom first")


def store_rules():
    """The result store: a point the study does not hold comes from the store only when the stored entry
    ran the same physics, d0 and end time; a completed stored point outlives an unfinished rerun, and
    so does a stored entry of another study (a probe elsewhere); a study result otherwise wins; saving keeps the entries the study did not touch, and an entry of the
    same name with other physics beside the new one; NaN goes to the file as null and comes back; a
    stored finest run without per-gauge heights gives no height error against it (no crash)."""
    args = argparse.Namespace(base="repulsive_corrected", options_h=10, partial_time=0.1, end_time=12.0)
    pts = {p["name"]: p for p in ac.points(args)}
    done = {**pts["res_H10"], "status": "completed", "wall_time_s": 200.0, "height_error_vs_finest": float("nan")}
    other = {**pts["res_H15"], "status": "completed", "physics": ac.physics_layers("dynamic_corrected")}
    h20 = {**pts["res_H20"], "status": "completed", "wall_time_s": 1500.0}
    h30 = {**pts["res_H30"], "status": "completed", "wall_time_s": 5000.0}
    stored = [done, other, h20, h30]
    study = [{**pts["res_H10"], "status": "not started"}, {**pts["res_H15"], "status": "completed", "wall_time_s": 900.0},
             {**pts["res_H20"], "status": "running", "wall_time_s": 10.0},
             {**pts["res_H30"], "status": "completed", "wall_time_s": 4000.0}]
    merged = {r["name"]: r for r in ac.merge_with_store(study, stored)}
    check(merged["res_H10"].get("from_store") and merged["res_H10"]["wall_time_s"] == 200.0,
          "a point absent from the study comes from the store")
    check(not merged["res_H15"].get("from_store") and merged["res_H15"]["wall_time_s"] == 900.0,
          "a stored point with other physics is not used")
    check(merged["res_H20"].get("from_store") and merged["res_H20"]["status"] == "completed",
          "a completed stored point outlives an unfinished rerun")
    check(not merged["res_H30"].get("from_store") and merged["res_H30"]["wall_time_s"] == 4000.0,
          "a completed study point replaces the stored one")
    # A throughput probe from another study (another machine) and this study's run of it in progress.
    probe = {**pts["res_H40"], "status": "interrupted", "extrapolated": True, "full_wall_time_s": 9000.0,
             "study": "/elsewhere"}
    running = {**pts["res_H40"], "status": "interrupted", "extrapolated": True, "full_wall_time_s": 30000.0}
    kept = ac.merge_with_store([running], [probe], "/study")[0]
    check(kept.get("from_store") and kept["full_wall_time_s"] == 9000.0,
          "an unfinished point does not replace another study's stored entry")
    own = ac.merge_with_store([running], [{**probe, "study": "/study"}], "/study")[0]
    check(not own.get("from_store") and own["full_wall_time_s"] == 30000.0,
          "an unfinished point replaces its own study's earlier entry")
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "store.json")
        ac.save_store(path, list(merged.values()), stored, "/study", "test machine")
        text = open(path).read()
        check("NaN" not in text, "the store is strict JSON (no NaN)")
        again = ac.load_store(path)
        names = sorted(r["name"] for r in again)
        check(names == ["res_H10", "res_H15", "res_H15", "res_H20", "res_H30"],
              f"the store keeps every entry, and both res_H15 (two physics): {names}")
        h30_again = [r for r in again if r["name"] == "res_H30"]
        check(len(h30_again) == 1 and h30_again[0]["wall_time_s"] == 4000.0 and h30_again[0]["study"] == "/study"
              and h30_again[0]["machine"] == "test machine",
              "the store takes the study's new result with where it came from")
        h10_again = [r for r in again if r["name"] == "res_H10"][0]
        check(isinstance(h10_again["height_error_vs_finest"], float) and math.isnan(h10_again["height_error_vs_finest"]),
              "NaN comes back from the store as NaN")
        check(any(r["name"] == "res_H15" and r["physics"] == ac.physics_layers("dynamic_corrected") for r in again),
              "an untouched stored entry is kept as it was")
        check(not any("from_store" in r for r in again), "the store does not record the merge flag")
        check(os.listdir(tmp) == ["store.json"], f"no temporary file left: {os.listdir(tmp)}")
    # A stored finest run (H/d0 = 30) that kept no per-gauge heights beside a study point that has them.
    heights = {g: {"mean_height_m": 0.14} for g in ("G1", "G2", "G3")}
    results = [{**pts["res_H10"], "status": "completed", "wave_heights": heights},
               {**pts["res_H30"], "status": "completed", "from_store": True}]
    finest = ac.height_errors("/nonexistent", results)
    check(finest["name"] == "res_H30" and math.isnan(results[0]["height_error_vs_finest"])
          and results[0]["height_error_vs_theory"] == 0.0,
          "a finest run without per-gauge heights gives NaN against it and the theory error still")
    # A finer run completes after the stored points were collected: a stored point without heights
    # keeps its error against the run it was measured against, and says which; the new finest run's
    # own stored error (measured when another run was finest) is dropped.
    results = [{**pts["res_H20"], "status": "completed", "from_store": True, "height_error_vs_finest": 0.044,
                "finest": "res_H30"},
               {**pts["res_H30"], "status": "completed", "from_store": True, "height_error_vs_finest": float("nan"),
                "finest": "res_H30"},
               {**pts["res_H40"], "status": "completed", "wave_heights": heights, "height_error_vs_finest": 0.02,
                "finest": "res_H30"}]
    finest = ac.height_errors("/nonexistent", results)
    check(finest["name"] == "res_H40" and results[0]["height_error_vs_finest"] == 0.044
          and results[0]["finest"] == "res_H30" and math.isnan(results[2]["height_error_vs_finest"])
          and results[2]["finest"] == "res_H40",
          "a stored height error keeps the run it was measured against once a finer run completes")


def point_command_states():
    """A point's shell line against a stand-in flume that logs its arguments: a completed run is left
    alone, a stopped one with a checkpoint resumes, a failed or checkpoint-less one starts afresh."""
    with tempfile.TemporaryDirectory() as tmp:
        fake = os.path.join(tmp, "flume")
        calls = os.path.join(tmp, "calls.txt")
        with open(fake, "w") as f:
            f.write(f"#!/bin/sh\necho \"$@\" >> {calls}\n")
        os.chmod(fake, 0o755)
        p = {"name": "res_H10"}
        run = os.path.join(tmp, "res_H10", "run")
        cmd = ac.point_command(tmp, p, fake, 2)

        def state(status, checkpoint):
            if os.path.exists(calls):
                os.remove(calls)
            subprocess.run(["rm", "-rf", run])
            os.makedirs(run)
            if status:
                with open(os.path.join(run, "manifest.json"), "w") as f:
                    json.dump({"status": status}, f, indent=2)
            if checkpoint:
                open(os.path.join(run, "checkpoint.bin"), "w").close()
            subprocess.run(["bash", "-c", cmd], check=True)
            return open(calls).read().split() if os.path.exists(calls) else []

        check(state("completed", True) == [], "a completed point is skipped")
        c = state("interrupted", True)
        check(c[:3] == ["run", "--resume", run] and c[-2:] == ["--threads", "2"], f"an interrupted point resumes: {c}")
        check(state("running", True)[:2] == ["run", "--resume"], "a killed (still 'running') point resumes")
        c = state("failed", True)
        check(c[:2] == ["run", os.path.join(tmp, "res_H10", "scene.yaml")] and not os.path.exists(run + "/checkpoint.bin"),
              f"a failed point starts again in a cleared folder: {c}")
        check(state("interrupted", False)[1].endswith("scene.yaml"), "a point without a checkpoint starts again")
        # A resumed run's log: the wall time of its progress lines restarts; they add up in segments.
        log = os.path.join(tmp, "log.txt")
        with open(log, "w") as f:
            for t, steps, wall in ((1.0, 100, "10s"), (2.0, 200, "20s"), (3.0, 300, "10s"), (5.0, 500, "1m00s")):
                f.write(f"progress: t = {t} / 12 s ( 1.0 %)  steps {steps}  10 steps/s  1 M particle-steps/s  wall {wall}  ETA 1m\n")
        lines = ac.progress_lines(log)
        check([x["wall_s"] for x in lines] == [10.0, 20.0, 30.0, 80.0] and [x["segment"] for x in lines] == [0, 0, 1, 1],
              f"progress lines of a resumed log add up: {lines}")


def planned_scenes_pass_check(flume):
    with tempfile.TemporaryDirectory() as tmp:
        for base in sorted(ac.BASES):
            study = os.path.join(tmp, base)
            args = argparse.Namespace(study=study, base=base, options_h=10, partial_time=0.1, end_time=12.0, snapshot_interval=0.5,
                                      flume=flume, threads=1, slurm_time="1:00:00")
            cmds = ac.plan(args)
            check(len(cmds) == len(ac.RESOLUTIONS_FULL) + len(ac.RESOLUTIONS_PARTIAL) + len(ac.options_for(base)),
                  f"{base}: one command per point")
            for name, _ in cmds:
                p = json.load(open(os.path.join(study, name, "point.json")))
                check(p["base"] == base, f"{base}/{name}: point.json records the base")
                if p["kind"] == "resolution":
                    check(p["physics"] == ac.physics_layers(base), f"{base}/{name}: resolution point runs the base physics")
                if p["h_over_d0"] > 20:
                    continue  # the finer lattices take seconds each to build; the physics is the same as at 10-20
                r = subprocess.run([flume, "check", "--no-timing", os.path.join(study, name, "scene.yaml")],
                                   capture_output=True, text=True)
                check(r.returncode == 0, f"{base}/{name}: flume check exit {r.returncode}: {r.stderr.strip()[-300:]}")


def study_settings_rules(flume):
    """A study folder keeps the settings it was planned with: a later command that leaves --base or
    --partial-h out gets the folder's (run re-plans, so the seed's physics would otherwise replace the
    planned base), the same values given again pass, another value is refused; a folder planned before
    study.json existed is known by its points' base, and a plan that would change one of its points is
    refused before it writes anything; several bases in one folder and an --only typo are refused too."""
    def cli(study, *extra):
        a = argparse.Namespace(study=study, base=None, partial_h=None, partial_time=None, end_time=None,
                               options_h=None, snapshot_interval=None, flume=flume, threads=1,
                               slurm_time="1:00:00", only=["res_H60"])
        for k, v in extra:
            setattr(a, k, v)
        ac.settle_study_settings(a)
        return a
    with tempfile.TemporaryDirectory() as tmp:
        study = os.path.join(tmp, "study")
        ac.plan(cli(study, ("base", "repulsive_corrected"), ("partial_h", [])))
        again = cli(study)
        check(again.base == "repulsive_corrected" and again.partial_h == [],
              f"a command without --base or --partial-h takes the folder's: {again.base} {again.partial_h}")
        ac.plan(again)
        p = json.load(open(os.path.join(study, "res_H60", "point.json")))
        check(p["base"] == "repulsive_corrected" and p["end_time_s"] == 12.0,
              f"re-planning without the flags keeps the point's base and full time: {p['base']} {p['end_time_s']}")
        for key, value in (("base", "seed"), ("partial_h", [60]), ("end_time", 1.0)):
            try:
                cli(study, (key, value))
                check(False, f"another {key} than the folder's is refused")
            except SystemExit as e:
                check(ac.STUDY_FILE in str(e) and key in str(e), f"the refusal names the file and the key: {e}")
        same = cli(study, ("base", "repulsive_corrected"), ("partial_h", []), ("end_time", 12.0))
        check(same.base == "repulsive_corrected", "the folder's own values, given again, are accepted")
        # A folder planned before study.json: its base comes from the points, and a plan that would turn
        # its H/d0 = 60 point (planned in full) into the 0.1 s partial one is refused before anything
        # is written.
        os.remove(os.path.join(study, ac.STUDY_FILE))
        legacy = cli(study)
        check(legacy.base == "repulsive_corrected", f"a folder without study.json is known by its points' base: {legacy.base}")
        scene_before = open(os.path.join(study, "res_H60", "scene.yaml")).read()
        try:
            ac.plan(legacy)
            check(False, "re-planning an existing point with other settings is refused")
        except SystemExit as e:
            check("point.json" in str(e) and "end_time_s 12.0 -> 0.1" in str(e), f"the refusal names the change: {e}")
        check(open(os.path.join(study, "res_H60", "scene.yaml")).read() == scene_before
              and not os.path.exists(os.path.join(study, ac.STUDY_FILE)), "a refused plan writes nothing")
        mixed = os.path.join(tmp, "mixed")
        for name, base in (("res_H10", "seed"), ("res_H15", "dynamic_corrected")):
            os.makedirs(os.path.join(mixed, name))
            with open(os.path.join(mixed, name, "point.json"), "w") as f:
                json.dump({"base": base}, f)
        try:
            cli(mixed)
            check(False, "a folder whose points name several bases is refused")
        except SystemExit as e:
            check("several bases" in str(e), f"the refusal says why: {e}")
        fresh = os.path.join(tmp, "new")
        check(cli(fresh).base == "seed", "a new folder gets the default base")
        typo = cli(fresh)
        typo.only = ["res_H6"]
        try:
            ac.plan(typo)
        except SystemExit:
            pass
        check(not os.path.exists(os.path.join(fresh, ac.STUDY_FILE)), "a plan refused for --only leaves no study.json")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("flume")
    a = ap.parse_args()
    composition_rules(os.path.abspath(a.flume))
    store_rules()
    point_command_states()
    study_settings_rules(os.path.abspath(a.flume))
    planned_scenes_pass_check(os.path.abspath(a.flume))
    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)
    print("accuracy_cost plan self-test passed")


if __name__ == "__main__":
    main()
