# Wave decay study, variant best15: the best combination (best.yaml: Wendland C2, h_coef 1.3, alpha 0.001,
# CFL 0.4) at H/d0 = 15 (d0 = 0.1/15 m).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_best15
description: >
  SPH, depth 0.325 m, vertical wall at 7.5 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.00667 m,
  piston without absorption or drift correction, 2-period ramp, gauges every 0.5 m.
d0_m: 0.0066666667
physics:
  kernel: {name: wendland_c2, h_coef: 1.3}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  viscosity: {alpha: 0.001}
