# Bad scene: a fixed communication step longer than the two-signal inlet's sample step (0.0275
# sqrt(d/g) = 5 ms at d = 0.325 m) would skip its samples.
# expect-line: 14
# expect-key: coupling.step_s
# expect-text: expected at most the two-signal inlet's sample step
name: hybrid_two_signal_fixed_step_too_long
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
coupling:
  communication_step: fixed
  step_s: 0.01
hybrid:
  interface_x_m: 2.5
  inlet: {absorber: two_signal}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [4.8, 0.0], [4.8, 0.7]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [4.8, 0.0], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
