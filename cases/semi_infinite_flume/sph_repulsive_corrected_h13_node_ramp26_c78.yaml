# sph_repulsive_corrected_h13_node_ramp_c78.yaml with the generation ramp over 26 s (20 periods)
# instead of 20.8 s and the run to 55 s. That run (corner 7.8 s) peaked at a paddle mean of 5.26 mm =
# 5.2 % of S at 23.1 s, just after its ramp, as the slow-ramp run did (6.10 mm at 23.2 s): the bias
# through the PI loop goes with how fast the gauge's mean builds up, which the ramp sets (10.4 s ->
# 20.8 s took 10.2 % to 6.0 %). A ramp 1.25 times longer should take the peak to about 4.2-4.4 mm
# (scaling as the last doubling did; a replay cannot predict a change of the generated wave). The
# corner stays at 7.8 s, where the long waves are still absorbed (|R| 0.93 at 8 s); replays of the c78
# record put a 7.0 s corner at 4.5 % but with |R| near 1 at 8 s. Declared before the run: judged from
# 28 s (2 s after the ramp, as before), semi_infinite_analyse.py --from-s 28; 55 s leaves 20.8 periods.
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp26_c78
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/6
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 20 periods.
end_time_s: 55.0
d0_m: 0.01
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 6.1, z_min_m: -0.05, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [5.865, 0.0], [5.865, 0.75]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.75}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [5.865, 0.0], [5.865, 0.75], [0.0, 0.75]]
      level_m: 0.325
  lattice_origin_m: [0.0, 0.0]
physics:
  # The built lattice settles next to the paddle in the first half second (the paddle gauge read
  # 3-5 mm low); the run starts after 1 s of settling and the gauge is tared then (README).
  settle_s: 1.0
  # With max_particles_in_walls 0 (the default) the seed's wall terms (walls.strength: seed) stopped
  # the run at t = 7.82 s (a particle behind the moving paddle near the surface); the hardened walls
  # (the default) at 22.05 s (a particle sliding down the far wall, on its line). Up to 5 tolerated.
  # (sph_wendland.yaml: with 5 it stopped at t = 35.24 s); 10 are tolerated.
  # With the walls' pressure term acting in front of the wall line only, particles went under the
  # paddle's toe and fell out of the domain behind it (6 lost by t = 17.65 s); since it also acts
  # just behind the line (RepulsiveWalls::pressure_acts) none is lost and at most 1 is in a wall.
  monitors: {max_particles_in_walls: 10}
  # The seed's kernel at h_coef 1.3 with the gradient correction (README, session 7: incident height
  # -8..-12 % against -11..-14 % at h_coef 0.92).
  kernel: {name: quadratic, h_coef: 1.3, gradient_correction: true}
  walls: {name: repulsive_walls, pressure_term: true}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  viscosity: {name: artificial_viscosity, alpha: 0.01}
  density: {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
controller:
  # 0.06 m as in sph_wendland.yaml (outside its support 2h = 0.045 m; here 2h = 0.026 m; at 0.04 m the gauge read
  # +1.5..+3.7 mm high in waves and the paddle drifted 61 mm).
  gauge_distance_m: 0.06
  generation: {signal: regular, period_s: 1.3, height_m: 0.10, ramp_duration_s: 26.0}
  absorption: {filter: rational_fit, compensate_gauge_distance: true}
  # PI at omega/6 with the fold (wavemaker.md section 3): |R| at T unchanged; see the head comment.
  drift: {method: pi_position_loop, corner_period_s: 7.8, damping_ratio: 1.0, fold_period_s: 1.3}
  limits: {max_displacement_m: 0.25}
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.06}
  - {name: G1, kind: surface_elevation, x_m: 2.5}
  - {name: G2, kind: surface_elevation, x_m: 2.9}
  - {name: G3, kind: surface_elevation, x_m: 3.3}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 1.0
  checkpoint_wall_interval_s: 300.0   # resume with: flume run --resume RUN_DIR
