# Bad scene: a mean-level compensation whose low-pass has no time constant.
# expect-line: 31
# expect-key: controller.absorption.mean_level_time_constant_s
# expect-text: expected a number in s, >= 0.001, got 0
# A small piston wave flume: regular waves of the seed's period over the seed's depth, generated
# by the piston controller with active absorption and drift correction, running up a 1:4 beach.
# Coarse (H/d0 = 5) so that it runs in about a minute on 2 cores: the default scene of the README.
name: wave_flume
description: >
  Piston flume, depth 0.325 m, regular waves T = 1.3 s, H = 0.10 m, 6 s of flow; gauges at 1 m
  and 2 m, the absorption gauge on the paddle, a 1:4 beach from x = 3 m.
end_time_s: 6.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
  lattice_origin_m: [0.0, 0.0]
physics:
  viscosity: {name: artificial_viscosity, alpha: 0.02}
controller:
  gauge_distance_m: 0.06
  generation: {signal: regular, period_s: 1.3, height_m: 0.10, ramp_duration_s: 2.6}
  absorption: {filter: rational_fit, mean_level_period_s: 1.3, mean_level_time_constant_s: 0}
  drift: {method: pi_position_loop, corner_period_s: 65.0}
  limits: {max_displacement_m: 0.2}
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.06}
  - {name: G1, kind: surface_elevation, x_m: 1.0}
  - {name: G2, kind: surface_elevation, x_m: 2.0}
  - {name: runup, kind: run_up, from_m: [3.0, 0.0], to_m: [4.8, 0.45], band_m: 0.04}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 0.5
