# Wave decay study, variant h15cfl04: the base at H/d0 = 15 (d0 = 0.1/15 m) with CFL 0.4
# (CFL 0.4 did not change the decay at H/d0 = 10 and halves the steps).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_h15cfl04
description: >
  SPH, depth 0.325 m, vertical wall at 7.5 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.00667 m,
  piston without absorption or drift correction, 2-period ramp, gauges every 0.5 m.
d0_m: 0.0066666667
physics:
  time_integrator: {name: predictor_corrector, cfl: 0.4}
