# Bad scene: a submerged bar drawn as a wall in front of the hybrid interface (the far field is a flat-bed flume).
# expect-line: 12
# expect-key: hybrid.interface_x_m
# expect-text: expected no structure in front of the interface
name: hybrid_bar_in_far_field
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
hybrid:
  interface_x_m: 2.0
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7]]
    - name: bar
      points_m: [[1.2, 0.0], [1.2, 0.1], [1.0, 0.1], [1.0, 0.0]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [3.0, 0.0], [4.8, 0.45], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
