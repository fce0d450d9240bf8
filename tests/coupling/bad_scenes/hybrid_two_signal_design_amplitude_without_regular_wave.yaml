# Bad scene: a two-signal inlet's Stokes design amplitude with no controller generating regular waves
# (the phase speed is taken at that wave's period).
# expect-line: 17
# expect-key: hybrid.inlet.two_signal.design_amplitude_m
# expect-text: a controller generating regular waves
name: hybrid_two_signal_design_amplitude_without_regular_wave
end_time_s: 1.0
d0_m: 0.02
still_water_level_m: 0.325
domain: {x_min_m: -0.3, x_max_m: 5.0, z_min_m: -0.1, z_max_m: 0.8}
fluid: hybrid
hybrid:
  interface_x_m: 2.5
  inlet:
    absorber: two_signal
    two_signal:
      design_amplitude_m: 0.05
geometry:
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [4.8, 0.0], [4.8, 0.7]]
  paddle: {rest_x_m: 0.0, z_bottom_m: 0.0, z_top_m: 0.7}
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [4.8, 0.0], [4.8, 0.7], [0.0, 0.7]]
      level_m: 0.325
