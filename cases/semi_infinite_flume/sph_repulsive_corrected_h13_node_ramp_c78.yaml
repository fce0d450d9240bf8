# sph_repulsive_corrected_h13_node_ramp.yaml with the PI drift corner at 7.8 s (omega/6) instead of
# 9.75 s (omega/7.5), chosen by replaying that run's gauge record through other corners.
base: sph_repulsive_corrected_h13_node_ramp.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp_c78
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/6
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 16 periods.
controller:
  # PI at omega/6 with the fold (wavemaker.md section 3): |R| at T unchanged. Chosen by replaying the
  # base's run's gauge record through other corners, open loop (`flume replay RUN --controller-scene
  # VARIANT --out DIR`, docs/coupling.md "Replaying a gauge record"): the paddle's largest one-period
  # mean from 23 s would be 4.42 mm = 4.4 % of S at 7.8 s (6.10 mm = 6.0 % at 9.75 s, reproduced bit
  # for bit by the replay; 3.41 mm at 6.5 s, 2.51 mm at 5.2 s). 7.8 s keeps the analytic |R| of the
  # long waves below 1 (0.79 at the first seiche, 6.8 s; 0.93 at 8 s; 0.92 and 1.05 with 6.5 s) and
  # the second harmonic's at 0.13 (0.07 at 9.75 s). Declared before the run: judged from 23 s, as the
  # ramp scene (semi_infinite_analyse.py --from-s 23); the prediction is open loop and the run is its
  # check. Still critically damped and folded at 1.3 s.
  drift: {corner_period_s: 7.8}
