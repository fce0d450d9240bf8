# The acceptance scene (sph_repulsive_corrected_h13_node_ramp26_c78.yaml) cut as the hybrid at 2.3 m is,
# but all SPH: the paddle stands where the hybrid's inlet does, absorbing with the inlet's filter
# (rational_fit order 4, the gauge 0.06 m in front) and its drift loop (PI at 50 s, zeta 0.707, not
# folded), so that the hybrid `sph_hybrid.yaml --set hybrid.interface_x_m=2.3` can be compared with an
# SPH flume of its near field's length (docs/coupling.md, "The inlet against an SPH paddle").
base: sph_repulsive_corrected_h13_node_ramp26_c78.yaml
name: semi_infinite_flume_sph_paddle_at_2_3
description: >
  SPH from a paddle at x = 2.3 m to the vertical wall at 5.865 m, depth 0.325 m, regular waves
  T = 1.3 s, H = 0.10 m, d0 = 0.01 m; the acceptance scene's physics, the hybrid inlet's absorber.
domain: {x_min_m: 2.0, x_max_m: 6.1, z_min_m: -0.05, z_max_m: 0.8}
geometry:
  walls:
    - name: flume
      points_m: [[2.05, 0], [5.865, 0], [5.865, 0.75]]
  paddle: {rest_x_m: 2.3, z_bottom_m: 0, z_top_m: 0.75}
  fills:
    - name: water
      polygon_m: [[2.3, 0], [5.865, 0], [5.865, 0.75], [2.3, 0.75]]
      level_m: 0.325
  lattice_origin_m: [2.3, 0]
controller:
  # the hybrid inlet's defaults (hybrid.inlet: docs/scene_format.md)
  absorption: {filter: rational_fit, rational_fit_order: 4, compensate_gauge_distance: true}
  drift: {method: pi_position_loop, corner_period_s: 50, damping_ratio: 0.7071067811865476, fold_period_s: 0}
