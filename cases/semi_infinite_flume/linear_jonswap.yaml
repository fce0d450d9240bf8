# The semi-infinite flume in the modal surrogate with an irregular sea: JONSWAP, gamma 3.3, T_p = 1.3 s
# (k_p h = 1.0), H_m0 = 0.0325 m (H_m0/h = 0.1), 200 components over 0.5-3 f_p (the signal repeats
# after 260 s), 1000 peak periods. Otherwise linear.yaml (the same absorber and drift loop).
base: linear.yaml
name: semi_infinite_flume_linear_jonswap
description: >
  Linear surrogate, depth 0.325 m, wall at 6 m, JONSWAP sea (T_p = 1.3 s, H_m0 = 0.0325 m, gamma 3.3),
  absorbing piston (rational_fit order 1, gauge on the paddle), PI drift loop folded at T_p, 1000 T_p.
controller:
  generation: {signal: jonswap, significant_height_m: 0.0325, peak_period_s: 1.3, peak_enhancement: 3.3,
               ramp_duration_s: 5.2}
