# Wave decay study, variant mdbc: mDBC walls (free slip, sph/physics/mdbc_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (docs/wave_decay.md): the physics of
# cases/semi_infinite_flume/sph.yaml (H/d0 = 10, artificial viscosity alpha = 0.01, delta-SPH 0.1,
# quadratic kernel, predictor-corrector, repulsive walls) in a 7.5 m flume, generation only.
# The wall is far enough that every gauge (0.5-3.5 m) sees at least 3 periods of fully ramped
# incident wave before the wall's reflection returns (group velocity 1.2 m/s): at x = 3.5 m the
# ramped wave is complete at 2.6 + 3.5/1.2 = 5.5 s and the reflection arrives at
# (2 * 7.5 - 3.5)/1.2 = 9.6 s.
name: wave_decay_mdbc
description: >
  SPH, depth 0.325 m, vertical wall at 7.5 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  piston without absorption or drift correction, 2-period ramp, gauges every 0.5 m.
end_time_s: 10.0
d0_m: 0.01
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 7.6, z_min_m: -0.05, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [7.5, 0.0], [7.5, 0.75]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.75}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [7.5, 0.0], [7.5, 0.75], [0.0, 0.75]]
      level_m: 0.325
  lattice_origin_m: [0.0, 0.0]
physics:
  monitors: {max_particles_in_walls: 5}
  walls: {name: mdbc_walls, slip: free_slip}
  viscosity: {name: artificial_viscosity, alpha: 0.01}
  density: {name: delta_sph, delta: 0.1}
controller:
  gauge_distance_m: 0.04
  generation: {signal: regular, period_s: 1.3, height_m: 0.10, ramp_duration_s: 2.6}
  absorption: {filter: none}
  drift: {method: none}
  limits: {max_displacement_m: 0.25}
coupling: {record_every_n_steps: 10}
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.04}
  - {name: G050, kind: surface_elevation, x_m: 0.5}
  - {name: G100, kind: surface_elevation, x_m: 1.0}
  - {name: G150, kind: surface_elevation, x_m: 1.5}
  - {name: G200, kind: surface_elevation, x_m: 2.0}
  - {name: G250, kind: surface_elevation, x_m: 2.5}
  - {name: G300, kind: surface_elevation, x_m: 3.0}
  - {name: G350, kind: surface_elevation, x_m: 3.5}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 0.0
  checkpoint_wall_interval_s: 300.0
