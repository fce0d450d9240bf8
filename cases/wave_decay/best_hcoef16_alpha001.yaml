# Wave decay study, variant best_hcoef16_alpha001: best_hcoef16.yaml with the base alpha 0.01: Wendland C2,
# h_coef 1.6, alpha 0.01, CFL 0.4 (the recommended scene change with the safer viscosity).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_best_hcoef16_alpha001
physics:
  kernel: {name: wendland_c2, h_coef: 1.6}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
