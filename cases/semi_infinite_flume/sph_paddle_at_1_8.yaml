# sph_paddle_at_2_3.yaml with the paddle at 1.8 m, where `sph_hybrid.yaml` has its inlet.
base: sph_paddle_at_2_3.yaml
name: semi_infinite_flume_sph_paddle_at_1_8
description: >
  SPH from a paddle at x = 1.8 m to the vertical wall at 5.865 m, depth 0.325 m, regular waves
  T = 1.3 s, H = 0.10 m, d0 = 0.01 m; the acceptance scene's physics, the hybrid inlet's absorber.
domain: {x_min_m: 1.5, x_max_m: 6.1, z_min_m: -0.05, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[1.55, 0], [5.865, 0], [5.865, 0.75]]
  paddle: {rest_x_m: 1.8, z_bottom_m: 0, z_top_m: 0.75}
  fills:
    - name: water
      polygon_m: [[1.8, 0], [5.865, 0], [5.865, 0.75], [1.8, 0.75]]
      level_m: 0.325
  lattice_origin_m: [1.8, 0]
