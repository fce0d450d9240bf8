# whole.yaml as a hybrid (docs/coupling.md, "Hybrid fluid"): the modal linear far field from the paddle
# to the interface at 2.3 m, SPH behind the inlet there, with the SPH gauges D020-D350 at the same
# distances from the inlet as whole.yaml's from the paddle; 3 s longer, as the wave reaches the inlet
# 2.3 m / 1.2 m/s later (the wall's reflection is back at the farthest gauge, 5.8 m, only after 13 s at
# the group velocity). F060-F220 are far-field gauges.
base: whole.yaml
name: hybrid_inlet_hybrid
description: >
  Hybrid: linear far field from the paddle to 2.3 m, SPH from there to the vertical wall at 11 m,
  depth 0.325 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m, the filter inlet, SPH gauges
  0.2-3.5 m behind the inlet.
end_time_s: 13.0
fluid: hybrid
hybrid:
  interface_x_m: 2.3
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.04}
  - {name: F060, kind: surface_elevation, x_m: 0.6}
  - {name: F140, kind: surface_elevation, x_m: 1.4}
  - {name: F220, kind: surface_elevation, x_m: 2.2}
  - {name: D020, kind: surface_elevation, x_m: 2.5}
  - {name: D040, kind: surface_elevation, x_m: 2.7}
  - {name: D060, kind: surface_elevation, x_m: 2.9}
  - {name: D080, kind: surface_elevation, x_m: 3.1}
  - {name: D100, kind: surface_elevation, x_m: 3.3}
  - {name: D120, kind: surface_elevation, x_m: 3.5}
  - {name: D160, kind: surface_elevation, x_m: 3.9}
  - {name: D200, kind: surface_elevation, x_m: 4.3}
  - {name: D250, kind: surface_elevation, x_m: 4.8}
  - {name: D300, kind: surface_elevation, x_m: 5.3}
  - {name: D350, kind: surface_elevation, x_m: 5.8}
