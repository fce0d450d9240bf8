# Bad scene: two absorption gauges in a linear-flume scene (the surrogate measures at one).
# expect-line: 26
# expect-key: probes[1].kind
# expect-text: the linear fluid measures at one absorption gauge
# Semi-infinite flume in the modal linear surrogate: the piston with active absorption (rational
# fit G1) and drift correction generates regular waves (kh = 1.01) towards a fully reflecting wall
# 6 m away; the paddle must swallow what comes back. 1000 periods at T/100 in a few seconds.
name: semi_infinite_flume_linear
description: >
  Linear surrogate, depth 0.325 m, wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, absorbing
  piston (rational_fit order 1, gauge on the paddle), PI drift loop at omega/50, 1000 periods.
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
  drift: {method: pi_position_loop, corner_period_s: 65.0}   # omega_c = omega / 50
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.0}
  - {name: eta_paddle_far, kind: paddle_surface_elevation, offset_m: 0.5}
  - {name: G1, kind: surface_elevation, x_m: 2.5}
  - {name: G2, kind: surface_elevation, x_m: 2.9}
  - {name: G3, kind: surface_elevation, x_m: 3.3}
output:
  probe_interval_s: 0.013
