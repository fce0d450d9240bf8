# sph_dynamic_corrected_ramp.yaml with repulsive walls and their pressure term instead of the dynamic
# boundary, written as its changes to sph_wendland.yaml: the still-water recipe with repulsive walls.
base: sph_wendland.yaml
name: semi_infinite_flume_sph_repulsive_corrected_ramp
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, generation ramp over 8 periods.
physics:
  # The seed's kernel with the gradient correction: a quarter of its uncorrected wave decay
  # (docs/wave_decay.md, kgc_cfl04), as in sph_kgc.yaml. The paddle gauge stays at sph_wendland.yaml's
  # 0.06 m (outside the Wendland support 2h = 0.045 m; here 2h = 0.026 m).
  kernel: {name: quadratic, h_coef: 0.92, gradient_correction: true}
  # Repulsive walls with their pressure term: the still-water recipe that meets 2 % with repulsive
  # walls (docs/physics.md), without the dynamic floor's no-slip friction that took the wave height
  # down (README, session 5). With the walls' pressure term acting in front of the wall line only,
  # particles went under the paddle's toe and fell out of the domain behind it (6 lost by
  # t = 17.65 s); since it also acts just behind the line (RepulsiveWalls::pressure_acts) none is
  # lost and at most 1 is in a wall (10 tolerated, sph_wendland.yaml).
  walls: {name: repulsive_walls, pressure_term: true}
  # delta-SPH with its hydrostatic correction (the still-water recipe, docs/physics.md).
  density: {hydrostatic_correction: true}
controller:
  # Over 8 periods (10.4 s) instead of 4: a slower start (the surrogate: about one point less paddle
  # drift; sph_dynamic_corrected_ramp.yaml: paddle mean 3.7 % of S).
  generation: {ramp_duration_s: 10.4}
  # Critically damped: zeta 1 gives 4.8 % of S in the surrogate (linear.yaml).
  drift: {damping_ratio: 1.0}
