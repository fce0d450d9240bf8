# Bad scene: the hybrid inlet's absorber is a user_rational filter without its coefficients.
# expect-line: 14
# expect-key: hybrid.inlet
# expect-text: user_rational
name: hybrid_inlet_without_coefficients
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
hybrid:
  interface_x_m: 2.0
  inlet:
    absorption: {filter: user_rational}
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
