# Wave decay study, variant best_hcoef16: best.yaml with h_coef 1.6 (h = 2.26 d0): Wendland C2,
# h_coef 1.6, alpha 0.001, CFL 0.4 (between h_coef 1.3, the lowest decay, and 2.0, more again).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_best_hcoef16
physics:
  kernel: {name: wendland_c2, h_coef: 1.6}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  viscosity: {alpha: 0.001}
