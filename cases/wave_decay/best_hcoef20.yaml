# Wave decay study, variant best_hcoef20: best.yaml with h_coef 2.0 (h = 2.83 d0): Wendland C2,
# h_coef 2.0, alpha 0.001, CFL 0.4 (more neighbours: h_coef 1.3 had halved the decay rate).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_best_hcoef20
physics:
  kernel: {name: wendland_c2, h_coef: 2.0}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
  viscosity: {alpha: 0.001}
