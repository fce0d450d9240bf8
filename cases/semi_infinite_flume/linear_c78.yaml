# linear.yaml with the PI drift corner at 7.8 s (omega/6) instead of 9.75 s (omega/7.5): the loop of the
# SPH acceptance scene sph_repulsive_corrected_h13_node_ramp26_c78.yaml, in the surrogate.
base: linear.yaml
name: semi_infinite_flume_linear_c78
description: >
  Linear surrogate, depth 0.325 m, wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, absorbing
  piston (rational_fit order 1, gauge on the paddle), PI drift loop at omega/6 folded into the
  absorption at T, 1000 periods.
# linear.yaml's value, restated here: tests/coupling/semi_infinite_flume_test.cpp shortens the run to
# 300 periods by rewriting this line in this file's own text.
end_time_s: 1300.0
controller:
  # Measured (session 12, `flume run cases/semi_infinite_flume/linear_c78.yaml --out runs/sif_linear_c78`,
  # 6 s): bounded over the 1000 periods (largest |X| 0.0183 m over 100-1300 s, the same in each 400 s),
  # the one-period paddle mean within 4.6 % of S after 10 s (9.75 s: 4.8 %), incident height 0.0983 m
  # over the last 100 periods (flume reflection --from-s 1170 --to-s 1300; target 0.10 m). Still
  # critically damped and folded at T, as in linear.yaml.
  drift: {corner_period_s: 7.8}
