# Wave decay study, variant best: the best combination of the one-change variants: Wendland C2, h_coef 1.3 (h = 1.84 d0),
# alpha 0.001, CFL 0.4 (CFL 0.4 did not change the decay and halves the steps).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_best
physics:
  kernel: {name: wendland_c2, h_coef: 1.3}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  viscosity: {alpha: 0.001}
