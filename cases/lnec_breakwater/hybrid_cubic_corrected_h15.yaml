# cubic_corrected_h15.yaml as a hybrid: the modal linear flume from the paddle to 2.5 m, SPH from there
# over G1-G4, the ramp, the breakwater and the tank (docs/coupling.md, Hybrid fluid). The same paddle
# (no active absorption), physics and probes; the inlet's absorber is the default (rational_fit order
# 4, gauge 0.06 m in front of the inlet, as the paddle's).
base: cubic_corrected_h15.yaml
name: lnec_breakwater_hybrid
description: >
  LNEC flume COI1 as a hybrid: linear far field from the paddle to 2.5 m, SPH from there (G1 at
  2.64 m); depth 0.325 m, regular waves H = 0.14 m, T = 1.3 s; H/d0 = 15.0.
fluid: hybrid
hybrid:
  interface_x_m: 2.5
