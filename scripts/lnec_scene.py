#!/usr/bin/python3
"""Writes the LNEC impermeable-breakwater scene (cases/lnec_breakwater) for a given resolution.

Geometry as tabulated in cases/lnec_breakwater/README.md (reconstructed from Didier et al., the seed
study, section 3): piston at x = 0, floor, 1:3 ramp from x = 3.62 m, 2:3 face through the pressure sensors P1/P2
(toe reconstructed at (4.141, 0.174)), crest, overtopping tank behind the crest. Reconstructed values
(crest elevation and width, tank size, ramp of the paddle signal) are parameters with documented
defaults, never constants elsewhere.

Usage: lnec_scene.py [--d0 M] [--absorption] [--second-order] [--crest-z M] [--end-time S] > scene.yaml
or import `scene_text(params)`. The scene depends on d0 beyond its `d0_m:` key (the pressure sensors
sit sensor_nudge_d0 d0 in front of the face, the run-up band is 2 d0 wide), hence a generator rather
than one scene with `--set d0_m=`; other keys (the physics) are changed with `flume run --set`.
"""
import argparse
import math
import sys

# Seed study / reference values (lnec_breakwater.md).
SEED_D0_M = 0.002321
DEPTH_M = 0.325
WAVE_HEIGHT_M = 0.14
WAVE_PERIOD_S = 1.3
END_TIME_S = 12.0
RAMP_START_X_M = 3.62
RAMP_SLOPE = 1.0 / 3.0          # 1:3 ramp (rise over run)
FACE_SLOPE = 2.0 / 3.0          # 2:3 face (reconstructed from P1 and P2)
FACE_TOE_M = (4.141, (4.141 - RAMP_START_X_M) * RAMP_SLOPE)  # on the ramp, z = 0.1737 m
GAUGES_X_M = {"G1": 2.64, "G2": 3.36, "G3": 3.62, "G4": 3.94}
PRESSURE_SENSORS_M = {"P1": (4.262, 0.2543), "P2": (4.372, 0.3276)}

DEFAULTS = {
    "d0_m": SEED_D0_M,
    "crest_z_m": 0.42,          # estimate: EurOtop inversion gives 0.37-0.46 m (reference file)
    "crest_width_m": 0.10,      # estimate: not in the paper
    "tank_length_m": 0.40,      # estimate: long enough to hold 0.07 m3/m with freeboard
    "tank_wall_top_m": 0.70,
    "ramp_duration_s": 1.3,     # estimate: one period (W1 is already a full-size wave in Table 2)
    "signal": "regular",        # the study's linear piston motion; regular_second_order: Madsen
    "absorption": False,        # the validation run had no active absorption
    "end_time_s": END_TIME_S,
    "sensor_nudge_d0": 0.25,    # P1/P2 moved this many d0 along the face normal into the fluid
    "probe_interval_s": 0.0025, # 400 Hz as the experiment
    "snapshot_times_s": None,
    "snapshot_interval_s": 0.5,
    "physics": {},              # scene physics overrides (nested dict)
    "threads": 0,
}


def face_x_at(z_m):
    """x on the 2:3 face at elevation z."""
    return FACE_TOE_M[0] + (z_m - FACE_TOE_M[1]) / FACE_SLOPE


def geometry(p):
    crest_front = (face_x_at(p["crest_z_m"]), p["crest_z_m"])
    crest_rear = (crest_front[0] + p["crest_width_m"], p["crest_z_m"])
    tank_end_x = crest_rear[0] + p["tank_length_m"]
    return crest_front, crest_rear, tank_end_x


def fmt(v):
    return f"{v:.6g}"


def pt(x, z):
    return f"[{fmt(x)}, {fmt(z)}]"


# With the monitor's default (0) every H/d0 = 10 variant stopped on one particle pushed through a
# wall (see physics_yaml); overrides of "monitors" replace the whole section, so start from this.
SEED_MONITORS = {"max_particles_in_walls": 5}


def physics_yaml(physics, threads):
    lines = ["physics:"]
    def emit(d, indent):
        for k, v in d.items():
            if isinstance(v, dict):
                lines.append(" " * indent + f"{k}:")
                emit(v, indent + 2)
            elif isinstance(v, list):
                lines.append(" " * indent + f"{k}: [{', '.join(str(x) for x in v)}]")
            elif isinstance(v, bool):
                lines.append(" " * indent + f"{k}: {'true' if v else 'false'}")
            else:
                lines.append(" " * indent + f"{k}: {v}")
    seed = {"kernel": {"name": "quadratic", "h_coef": 0.92},
            "viscosity": {"name": "sps_viscosity"},
            "density": {"name": "continuity"},
            "time_integrator": {"name": "predictor_corrector"},
            "walls": {"name": "repulsive_walls", "strength": "seed"},
            # With the monitor's default (0) every H/d0 = 10 variant stopped at t = 1.3-5.5 s on one
            # particle pushed through the wall: on the 2:3 face at the still level (x = 4.36 m, seed
            # and hardened walls) or behind the paddle face near the surface (h_coef 1.3-1.6), as in
            # the semi-infinite flume (cases/semi_infinite_flume/README.md). Up to 5 are tolerated
            # (one particle is 1/350 of the experiment's overtopping) and counted in diagnostics.csv.
            "monitors": dict(SEED_MONITORS)}
    for k, v in physics.items():
        seed[k] = v
    if threads:
        seed["threads"] = threads
    emit(seed, 2)
    return "\n".join(lines)


def scene_text(overrides=None):
    p = dict(DEFAULTS)
    p.update(overrides or {})
    d0 = p["d0_m"]
    crest_front, crest_rear, tank_end_x = geometry(p)
    z_top = p["tank_wall_top_m"]
    # Face normal into the fluid (left of travel up the face).
    t = (1.0 / math.hypot(1.0, FACE_SLOPE), FACE_SLOPE / math.hypot(1.0, FACE_SLOPE))
    n = (-t[1], t[0])
    nudge = p["sensor_nudge_d0"] * d0
    out = []
    out.append("# LNEC impermeable breakwater (seed study, Didier et al.): generated by scripts/lnec_scene.py;")
    out.append("# see cases/lnec_breakwater/README.md for every value and which ones are estimates.")
    out.append("name: lnec_breakwater" + ("_absorbing" if p["absorption"] else ""))
    out.append("description: >")
    out.append(f"  LNEC flume COI1, depth {DEPTH_M} m, regular waves H = {WAVE_HEIGHT_M} m, T = {WAVE_PERIOD_S} s,")
    out.append(f"  1:3 ramp from {RAMP_START_X_M} m, 2:3 face, crest z = {fmt(p['crest_z_m'])} m (estimate),")
    out.append(f"  overtopping tank; piston {'with' if p['absorption'] else 'without'} active absorption; H/d0 = {WAVE_HEIGHT_M / d0:.1f}.")
    out.append(f"end_time_s: {fmt(p['end_time_s'])}")
    out.append(f"d0_m: {d0:.8g}")
    out.append(f"still_water_level_m: {DEPTH_M}")
    out.append(f"domain: {{x_min_m: -0.2, x_max_m: {fmt(tank_end_x + 0.05)}, z_min_m: -0.05, z_max_m: {fmt(z_top + 0.1)}}}")
    out.append("geometry:")
    out.append("  walls:")
    out.append("    - name: flume")  # floor behind the paddle's travel to the ramp start
    out.append(f"      points_m: [{pt(-0.15, 0.0)}, {pt(RAMP_START_X_M, 0.0)}]")
    out.append("    - name: breakwater")  # ramp, face, crest, rear face, tank floor, tank end wall
    out.append("      points_m: [" + ", ".join([pt(RAMP_START_X_M, 0.0), pt(*FACE_TOE_M), pt(*crest_front),
                                                 pt(*crest_rear), pt(crest_rear[0], 0.0), pt(tank_end_x, 0.0),
                                                 pt(tank_end_x, z_top)]) + "]")
    out.append(f"  paddle: {{rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: {fmt(z_top - 0.1)}}}")
    out.append("  fills:")
    out.append("    - name: water")
    z_fill_top = DEPTH_M + 0.05
    out.append("      polygon_m: [" + ", ".join([pt(0.0, 0.0), pt(RAMP_START_X_M, 0.0), pt(*FACE_TOE_M),
                                                  pt(face_x_at(z_fill_top), z_fill_top), pt(0.0, z_fill_top)]) + "]")
    out.append(f"      level_m: {DEPTH_M}")
    out.append("  lattice_origin_m: [0.0, 0.0]")
    out.append(physics_yaml(p["physics"], p["threads"]))
    gauge_offset = 0.06
    out.append("controller:")
    out.append(f"  depth_m: {DEPTH_M}")
    out.append(f"  gauge_distance_m: {gauge_offset}")
    out.append(f"  generation: {{signal: {p['signal']}, period_s: {WAVE_PERIOD_S}, height_m: {WAVE_HEIGHT_M}, "
               f"ramp_duration_s: {fmt(p['ramp_duration_s'])}}}")
    if p["absorption"]:
        out.append("  absorption: {filter: rational_fit}")
        out.append("  drift: {method: pi_position_loop, corner_period_s: 65.0}")
    else:
        out.append("  absorption: {filter: none}")
        out.append("  drift: {method: none}")
    out.append("probes:")
    out.append(f"  - {{name: eta_paddle, kind: paddle_surface_elevation, offset_m: {gauge_offset}}}")
    for name, x in GAUGES_X_M.items():
        out.append(f"  - {{name: {name}, kind: surface_elevation, x_m: {x}}}")
    for name, (x, z) in PRESSURE_SENSORS_M.items():
        out.append(f"  - {{name: {name}, kind: point_pressure, x_m: {x + nudge * n[0]:.6f}, z_m: {z + nudge * n[1]:.6f}}}")
    region = [pt(crest_rear[0], -0.04), pt(tank_end_x + 0.04, -0.04), pt(tank_end_x + 0.04, z_top + 0.09),
              pt(crest_rear[0], z_top + 0.09)]
    out.append(f"  - {{name: tank, kind: overtopping_volume, region_m: [{', '.join(region)}]}}")
    out.append(f"  - {{name: runup, kind: run_up, from_m: {pt(*FACE_TOE_M)}, to_m: {pt(*crest_front)}, band_m: {fmt(2 * d0)}}}")
    out.append("output:")
    out.append(f"  probe_interval_s: {p['probe_interval_s']}")
    out.append(f"  snapshot_interval_s: {p['snapshot_interval_s']}")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d0", type=float, default=SEED_D0_M, help="particle spacing d0 [m]")
    ap.add_argument("--absorption", action="store_true", help="active absorption + drift loop")
    ap.add_argument("--second-order", action="store_true", help="Madsen second-order paddle motion")
    ap.add_argument("--crest-z", type=float, default=DEFAULTS["crest_z_m"])
    ap.add_argument("--end-time", type=float, default=END_TIME_S)
    a = ap.parse_args()
    sys.stdout.write(scene_text({"d0_m": a.d0, "absorption": a.absorption, "crest_z_m": a.crest_z,
                                 "end_time_s": a.end_time,
                                 "signal": "regular_second_order" if a.second_order else "regular"}))


if __name__ == "__main__":
    main()
