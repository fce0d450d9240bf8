# The SPH acceptance scene (sph_repulsive_corrected_h13_node_ramp26_c78.yaml) as a hybrid: the modal
# linear flume carries the wave from the paddle to 1.8 m, SPH only the last 4.07 m before the wall
# (two wavelengths), behind the inlet at the interface (docs/coupling.md, Hybrid fluid). The same
# paddle, controller, physics and gauges G1-G3 (now 0.7-1.5 m behind the inlet); F1-F3 are far-field
# gauges spaced as G1-G3 (`flume reflection RUN --gauges F1,F2,F3` separates the waves there).
base: sph_repulsive_corrected_h13_node_ramp26_c78.yaml
name: semi_infinite_flume_sph_hybrid
description: >
  Hybrid: linear far field from the paddle to 1.8 m, SPH from there to the vertical wall at 5.865 m,
  depth 0.325 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m; the acceptance scene's controller
  and physics.
fluid: hybrid
hybrid:
  interface_x_m: 1.8
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.06}
  - {name: F1, kind: surface_elevation, x_m: 0.6}
  - {name: F2, kind: surface_elevation, x_m: 1.0}
  - {name: F3, kind: surface_elevation, x_m: 1.4}
  - {name: G1, kind: surface_elevation, x_m: 2.5}
  - {name: G2, kind: surface_elevation, x_m: 2.9}
  - {name: G3, kind: surface_elevation, x_m: 3.3}
