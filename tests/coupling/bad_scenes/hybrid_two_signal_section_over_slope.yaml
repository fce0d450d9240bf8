# Bad scene: the two-signal inlet's near section (5 d = 1.625 m behind the interface) reaches the slope:
# its separation of the waves is a flat-bed one.
# expect-line: 13
# expect-key: hybrid.inlet_gauge_distance_m
# expect-text: expected the flat bed (z = 0 m) under the two-signal inlet's near section
name: hybrid_two_signal_over_slope
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
hybrid:
  inlet_gauge_distance_m: 1.625
  interface_x_m: 2.5
  inlet: {absorber: two_signal}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
