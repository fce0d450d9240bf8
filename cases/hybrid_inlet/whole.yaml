# The hybrid inlet study (cases/hybrid_inlet/README.md): the wave-decay flume's wave (generation only,
# no absorption or drift correction, 2-period ramp) with the semi-infinite flume's acceptance physics
# (cases/semi_infinite_flume/sph_repulsive_corrected_h13_node_ramp26_c78.yaml) and gauges from 0.2 m
# to 3.5 m in front of the paddle: how an SPH piston's wave develops over its first metres. The wall
# stands at 11 m, so that nothing it reflects, not even the ramp's long precursor at sqrt(g h) =
# 1.79 m/s, is back at 3.5 m before the 10 s end.
base: ../wave_decay/base.yaml
name: hybrid_inlet_whole
description: >
  SPH, depth 0.325 m, vertical wall at 7.5 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  piston without absorption or drift correction, the semi-infinite flume's acceptance physics, gauges
  0.2-3.5 m in front of the paddle, wall at 11 m.
domain: {x_min_m: -0.3, x_max_m: 11.1, z_min_m: -0.05, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [11.0, 0.0], [11.0, 0.75]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.75}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [11.0, 0.0], [11.0, 0.75], [0.0, 0.75]]
      level_m: 0.325
  lattice_origin_m: [0.0, 0.0]
physics:
  # the acceptance scene's: repulsive walls with their pressure term, quadratic kernel at h_coef 1.3
  # with the gradient correction, delta-SPH with its hydrostatic correction, CFL 0.4, 1 s settling
  monitors: {max_particles_in_walls: 10}
  kernel: {name: quadratic, h_coef: 1.3, gradient_correction: true}
  density: {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  walls: {name: repulsive_walls, strength: hardened, pressure_term: true}
  settle_s: 1.0
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.04}
  - {name: D020, kind: surface_elevation, x_m: 0.2}
  - {name: D040, kind: surface_elevation, x_m: 0.4}
  - {name: D060, kind: surface_elevation, x_m: 0.6}
  - {name: D080, kind: surface_elevation, x_m: 0.8}
  - {name: D100, kind: surface_elevation, x_m: 1.0}
  - {name: D120, kind: surface_elevation, x_m: 1.2}
  - {name: D160, kind: surface_elevation, x_m: 1.6}
  - {name: D200, kind: surface_elevation, x_m: 2.0}
  - {name: D250, kind: surface_elevation, x_m: 2.5}
  - {name: D300, kind: surface_elevation, x_m: 3.0}
  - {name: D350, kind: surface_elevation, x_m: 3.5}
