# hybrid_cubic_corrected_h15.yaml with the two-signal inlet (hybrid.inlet.absorber two_signal,
# docs/theory.md section 7): elevation and flux 1.34 m (4.1 d) on both sides of the interface, which
# moves to 2.0 m; the near section (3.34 m) stays on the flat bed before the ramp at 3.63 m, and the far
# one keeps 2 d from the paddle. G1 at 2.64 m lies 0.64 m behind the inlet.
base: hybrid_cubic_corrected_h15.yaml
name: lnec_breakwater_hybrid_two_signal
description: >
  LNEC flume COI1 as a hybrid with the two-signal inlet: linear far field from the paddle to 2.0 m,
  SPH from there (G1 at 2.64 m); depth 0.325 m, regular waves H = 0.14 m, T = 1.3 s; H/d0 = 15.0.
hybrid:
  interface_x_m: 2.0
  inlet_gauge_distance_m: 1.34
  inlet:
    absorber: two_signal
