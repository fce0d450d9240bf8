# The SPH semi-infinite flume of sph_repulsive_corrected_h13_node_ramp26_c78.yaml (the physics that
# propagates best, both regular-wave targets met) with the irregular sea of linear_jonswap.yaml:
# JONSWAP, gamma 3.3, T_p = 1.3 s (k_p h = 1.0), H_m0 = 0.0325 m (H_m0/h = 0.1), 200 peak periods after
# a 10.4 s ramp. About 6 h on 2 threads (flume check: 77,770 particles, 1.36 M steps); it checkpoints
# every 5 minutes of wall time, so it may span sessions: flume run --resume RUN_DIR. Analyse with
#   scripts/absorber_report.py RUN_DIR --from-s 20   (the absorber's K_r and R(f), the paddle's drift)
base: sph_repulsive_corrected_h13_node_ramp26_c78.yaml
name: semi_infinite_flume_sph_jonswap
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m, JONSWAP sea (T_p = 1.3 s, H_m0 = 0.0325 m, gamma 3.3),
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at 7.8 s
  folded at T_p; repulsive walls with their pressure term, gradient and hydrostatic corrections,
  quadratic kernel at h_coef 1.3; 200 peak periods.
end_time_s: 270.4
# H_m0/d0 = 6.5 (the regular-wave scenes have H/d0 = 10). At the base's d0 = 0.01 m (H_m0/d0 = 3.25)
# the first 44 s lost the sea on its way: incident H_m0 at G1-G3 0.0186 m over 20-43 s, -43 % of the
# target (scripts/absorber_report.py); most waves of a sea are smaller than its H_m0.
d0_m: 0.005
controller:
  # 200 components over 0.5-3 f_p repeat after 260 s (linear_jonswap.yaml); eight peak periods of ramp.
  generation: {signal: jonswap, significant_height_m: 0.0325, peak_period_s: 1.3, peak_enhancement: 3.3,
               ramp_duration_s: 10.4}
