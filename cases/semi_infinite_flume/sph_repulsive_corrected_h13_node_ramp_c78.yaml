# sph_repulsive_corrected_h13_node_ramp.yaml with the PI drift corner at 7.8 s (omega/6) instead of
# 9.75 s (omega/7.5). Chosen by replaying that run's gauge record through other corners, open loop
# (`flume replay RUN --controller-scene VARIANT --out DIR`, docs/coupling.md "Replaying a gauge
# record"): the paddle's largest one-period mean from 23 s would be 4.42 mm = 4.4 % of S at 7.8 s
# (6.10 mm = 6.0 % at 9.75 s, reproduced bit for bit by the replay; 3.41 mm at 6.5 s, 2.51 mm at 5.2 s).
# 7.8 s keeps the analytic |R| of the long waves below 1 (0.79 at the first seiche, 6.8 s; 0.93 at
# 8 s; 0.92 and 1.05 with 6.5 s) and the second harmonic's at 0.13 (0.07 at 9.75 s); |R| at T is
# unchanged (the fold). Declared before the run: judged from 23 s, as the ramp scene
# (semi_infinite_analyse.py --from-s 23); the prediction is open loop and the run is its check.
# sph_repulsive_corrected_h13_node.yaml with the generation ramp twice as long (20.8 s, 16 periods)
# and the run 14 s longer (50 s): whether the paddle's excursion when the reflection comes back
# (-10.2 mm at 15 s there, 10.2 % of S) follows how fast the gauge's mean rises (a bias ramp through
# the PI drift loop moves the paddle about G b' / omega_c^2 instead of G b / (e omega_c) for a step;
# docs/coupling.md). Judge from 23 s, after the ramp: semi_infinite_analyse.py --from-s 23.
# sph_repulsive_corrected_h13.yaml with the far wall at 5.865 m instead of 6.0 m, so that the paddle
# gauge (0.06 m) sits at a node of the standing wave's second-order mean level (docs/coupling.md,
# "Where the paddle gauge sits"): eta_mean(x) = (A^2 k / 4) coth(2kh) cos(2k(L - x)) + c is +5.9 mm
# at the gauge with the wall at 6.0 m and 0.0 mm here (c keeps the volume; k = 3.109 1/m). The
# linear absorber reads that mean level as a slow reflected wave; here there is none to read.
# sph_repulsive_corrected_ramp.yaml with the seed's quadratic kernel widened to h_coef 1.3
# (h = 1.84 d0, about 42 neighbours instead of 21): the uncorrected kernel at this width decayed half
# as fast as at 0.92 (docs/wave_decay.md, hcoef13); here with the gradient correction on top.
# sph_dynamic_corrected_ramp.yaml with repulsive walls and their pressure term instead of the dynamic
# boundary: the still-water recipe that meets 2 % with repulsive walls (docs/physics.md), without the
# dynamic floor's no-slip friction that took the wave height down (README, session 5).
# Semi-infinite flume in SPH at coarse resolution (H/d0 = 10): the same paddle, controller and
# wave as linear.yaml, a vertical wall 6 m from the paddle. The reflection is back at the paddle
# after about 10 s (group velocity 1.2 m/s); 36 s cover 20 periods after that.
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp_c78
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/6
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 16 periods.
end_time_s: 50.0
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
  generation: {signal: regular, period_s: 1.3, height_m: 0.10, ramp_duration_s: 20.8}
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
