# Bad scene: the two-signal inlet's far section, x_s behind the interface, comes within 2 d of the
# paddle (whose evanescent modes the separation would read).
# expect-line: 13
# expect-key: hybrid.inlet_gauge_distance_m
# expect-text: expected at most interface_x_m - 2 d = 1.35 m for the two-signal inlet
name: hybrid_two_signal_far_section_at_paddle
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
hybrid:
  inlet_gauge_distance_m: 1.5
  interface_x_m: 2.0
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
