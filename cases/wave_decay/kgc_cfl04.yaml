# Wave decay study, variant kgc_cfl04: cfl04.yaml (the base physics at CFL 0.4) with the kernel gradient
# correction (kernel.gradient_correction, sph/core/gradient_correction.hpp).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_kgc_cfl04
physics:
  kernel: {name: quadratic, h_coef: 0.92, gradient_correction: true}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
