# sph_repulsive_corrected_h13_node_ramp_c78.yaml with the generation ramp over 26 s (20 periods)
# instead of 20.8 s and the run to 55 s: a slower build-up of the gauge's mean, to lower the paddle's peak.
base: sph_repulsive_corrected_h13_node_ramp_c78.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp26_c78
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/6
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 20 periods.
# Declared before the run: judged from 28 s (2 s after the ramp, as before),
# semi_infinite_analyse.py --from-s 28; 55 s leaves 20.8 periods.
end_time_s: 55.0
controller:
  # The base's run (corner 7.8 s) peaked at a paddle mean of 5.26 mm = 5.2 % of S at 23.1 s, just
  # after its ramp, as the slow-ramp run did (6.10 mm at 23.2 s): the bias through the PI loop goes
  # with how fast the gauge's mean builds up, which the ramp sets (10.4 s -> 20.8 s took 10.2 % to
  # 6.0 %). A ramp 1.25 times longer should take the peak to about 4.2-4.4 mm (scaling as the last
  # doubling did; a replay cannot predict a change of the generated wave).
  generation: {ramp_duration_s: 26.0}
  # The drift corner stays at the base's 7.8 s, where the long waves are still absorbed (|R| 0.93 at
  # 8 s); replays of the c78 record put a 7.0 s corner at 4.5 % but with |R| near 1 at 8 s.
