# The SPH semi-infinite flume that meets both targets at H/d0 = 10 (README, "Measured results"):
# sph_wendland.yaml with the corrected physics (repulsive walls with their pressure term, the seed's
# quadratic kernel widened to h_coef 1.3 with the gradient correction, delta-SPH's hydrostatic
# correction), the far wall at 5.865 m (the paddle gauge at a node of the standing wave's mean level),
# a critically damped PI drift loop at omega/6 (7.8 s, chosen by replay), the generation ramp over 26 s
# (20 periods) and the run to 55 s. Each key below says why; how the line was reached, and its
# intermediate scenes (removed from cases/): docs/studies/2026-12-23-semi-infinite-flume-scene-pruning.md.
base: sph_wendland.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp26_c78
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/6
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 20 periods.
# Declared before the run: judged from 28 s (2 s after the ramp, as before),
# semi_infinite_analyse.py --from-s 28; 55 s leaves 20.8 periods.
end_time_s: 55.0
geometry:
  # The wall at 5.865 m (docs/studies/2026-12-24-semi-infinite-flume-coupling-experiments.md,
  # "Where the paddle gauge sits"): eta_mean(x) =
  # (A^2 k / 4) coth(2kh) cos(2k(L - x)) + c is +5.9 mm at the gauge with the wall at 6.0 m and
  # 0.0 mm here (c keeps the volume; k = 3.109 1/m). The linear absorber reads that mean level as a
  # slow reflected wave; here there is none to read. Both lists replace the base's whole; the domain
  # (to 6.1 m), the paddle and the lattice origin are the base's.
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [5.865, 0.0], [5.865, 0.75]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [5.865, 0.0], [5.865, 0.75], [0.0, 0.75]]
      level_m: 0.325
physics:
  # The seed's kernel with the gradient correction: a quarter of its uncorrected wave decay
  # (docs/wave_decay.md, kgc_cfl04). h_coef 1.3 (h = 1.84 d0): about 42 neighbours instead of 21; the
  # uncorrected kernel at this width decayed half as fast as at 0.92 (docs/wave_decay.md, hcoef13);
  # here with the gradient correction on top (incident height -8..-12 % against -11..-14 % at h_coef
  # 0.92 with the wall at 6 m, the study report). 2h = 0.037 m: the paddle gauge at sph_wendland.yaml's
  # 0.06 m stays outside the kernel support.
  kernel: {name: quadratic, h_coef: 1.3, gradient_correction: true}
  # Repulsive walls with their pressure term: the still-water recipe that meets 2 % with repulsive
  # walls (docs/physics.md), without the dynamic floor's no-slip friction that took the wave height
  # down (the study report). With the walls' pressure term acting in front of the wall line only,
  # particles went under the paddle's toe and fell out of the domain behind it (6 lost by
  # t = 17.65 s); since it also acts just behind the line (RepulsiveWalls::pressure_acts) none is
  # lost: at most 1 in a wall in the first run with it (h_coef 0.92, the study report), at most 2 in
  # this scene's run (10 tolerated, sph_wendland.yaml).
  walls: {name: repulsive_walls, pressure_term: true}
  # delta-SPH with its hydrostatic correction (the still-water recipe, docs/physics.md).
  density: {hydrostatic_correction: true}
controller:
  # Over 26 s (20 periods) instead of sph.yaml's 5.2 s: the bias through the PI loop goes with how
  # fast the gauge's mean builds up, which the ramp sets. With the 7.8 s loop a 20.8 s ramp peaked at
  # a paddle mean of 5.26 mm = 5.2 % of S at 23.1 s, just after its ramp (the 9.75 s loop: 6.10 mm at
  # 23.2 s; 10.4 s -> 20.8 s took 10.2 % to 6.0 %). A ramp 1.25 times longer should take the peak to
  # about 4.2-4.4 mm (scaling as the last doubling did; a replay cannot predict a change of the
  # generated wave).
  generation: {ramp_duration_s: 26.0}
  # PI at omega/6 with the fold (wavemaker.md section 3): |R| at T unchanged. Chosen by replaying the
  # 20.8 s ramp run's gauge record (corner 9.75 s) through other corners, open loop (`flume replay RUN
  # --controller-scene VARIANT --out DIR`, docs/coupling.md "Replaying a gauge record"): the paddle's
  # largest one-period mean from 23 s would be 4.42 mm = 4.4 % of S at 7.8 s (6.10 mm = 6.0 % at
  # 9.75 s, reproduced bit for bit by the replay; 3.41 mm at 6.5 s, 2.51 mm at 5.2 s). 7.8 s keeps the
  # analytic |R| of the long waves below 1 (0.79 at the first seiche, 6.8 s; 0.93 at 8 s; 0.92 and
  # 1.05 with 6.5 s) and the second harmonic's at 0.13 (0.07 at 9.75 s); replays of the 7.8 s run's
  # record put a 7.0 s corner at 4.5 % but with |R| near 1 at 8 s. Critically damped: zeta 1 gives
  # 4.8 % of S in the surrogate (linear.yaml). Folded at 1.3 s (sph_wendland.yaml).
  drift: {corner_period_s: 7.8, damping_ratio: 1.0}
