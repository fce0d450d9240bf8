# linear.yaml with the PI drift corner at 7.8 s instead of 9.75 s: the loop of the SPH scene
# sph_repulsive_corrected_h13_node_ramp_c78.yaml (and _ramp26_c78) in the surrogate. Measured
# (session 12, `flume run cases/semi_infinite_flume/linear_c78.yaml --out runs/sif_linear_c78`, 6 s):
# bounded over the 1000 periods (largest |X| 0.0183 m over 100-1300 s, the same in each 400 s), the
# one-period paddle mean within 4.6 % of S after 10 s (9.75 s: 4.8 %), incident height 0.0983 m
# over the last 100 periods (flume reflection --from-s 1170 --to-s 1300; target 0.10 m).
# Semi-infinite flume in the modal linear surrogate: the piston with active absorption (rational
# fit G1) and drift correction generates regular waves (kh = 1.01) towards a fully reflecting wall
# 6 m away; the paddle must swallow what comes back. 1000 periods at T/100 in a few seconds.
name: semi_infinite_flume_linear_c78
description: >
  Linear surrogate, depth 0.325 m, wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, absorbing
  piston (rational_fit order 1, gauge on the paddle), PI drift loop at omega/6 folded into the
  absorption at T, 1000 periods.
end_time_s: 1300.0
fluid: linear
linear_flume:
  depth_m: 0.325
  length_m: 6.0
  mode_count: 480          # kappa_max = 480 pi / 6 m = 78/d: the near field at the paddle resolved
  max_step_s: 0.013        # T/100
controller:
  gauge_distance_m: 0.0
  generation: {signal: regular, period_s: 1.3, height_m: 0.10, ramp_duration_s: 5.2}
  absorption: {filter: rational_fit}
  # omega_c = omega / 7.5, critically damped, folded into the absorption at T (docs/wavemaker.md
  # section 3): the paddle's one-period mean stays within 4.8 % of S after 10 s over the 1000 periods
  # (zeta 0.707: 5.8 %; the unfolded loop at omega/50: 15.7 %; zeta 2: unbounded); the corner keeps
  # clear of the flume's first seiche (6.8 s; a folded 6.5 s corner grew unbounded).
  drift: {method: pi_position_loop, corner_period_s: 7.8, damping_ratio: 1.0, fold_period_s: 1.3}
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.0}
  - {name: G1, kind: surface_elevation, x_m: 2.5}
  - {name: G2, kind: surface_elevation, x_m: 2.9}
  - {name: G3, kind: surface_elevation, x_m: 3.3}
output:
  probe_interval_s: 0.013
