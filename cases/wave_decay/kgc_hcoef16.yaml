# Wave decay study, variant kgc_hcoef16: best_hcoef16_alpha001.yaml (Wendland C2, h_coef 1.6, alpha 0.01,
# CFL 0.4) with the kernel gradient correction (kernel.gradient_correction, sph/core/gradient_correction.hpp).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_kgc_hcoef16
physics:
  kernel: {name: wendland_c2, h_coef: 1.6, gradient_correction: true}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
